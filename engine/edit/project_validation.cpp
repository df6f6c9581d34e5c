#include "engine/edit/project_validation.h"

#include "engine/parsing/project_reader.h"
#include "engine/parsing/project_writer.h"
#include "engine/util/user_error.h"

namespace squama::edit {

std::string validation_error(const Project& p, const ScaleLibrary& scales) {
  std::string name = p.source_file.empty() ? "(unsaved project)" : p.source_file;
  try {
    read_project_text(project_to_toml(p), name, scales);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace squama::edit
