// Reads a project TOML file (format: projects/README.md) into a Project and
// validates it against the scale library. Every problem is a UserError naming
// file:line, the field, what is wrong and what is allowed.
#pragma once

#include <string>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama {

Project read_project(const std::string& file, const ScaleLibrary& scales);

// The same validation on TOML text (e.g. an edited project, before saving);
// `file` names it in messages and becomes Project::source_file.
Project read_project_text(const std::string& text, const std::string& file,
                          const ScaleLibrary& scales);

}  // namespace squama
