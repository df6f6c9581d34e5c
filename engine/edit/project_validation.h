// Validation of an in-memory (edited) project with exactly the rules of
// `squama check`: the project is written as TOML (engine/parsing/project_writer.h)
// and read back by the project reader. Line numbers in messages refer to the
// file that saving would write.
#pragma once

#include <string>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama::edit {

// The reader's error message, or "" when the project is valid.
std::string validation_error(const Project& project, const ScaleLibrary& scales);

}  // namespace squama::edit
