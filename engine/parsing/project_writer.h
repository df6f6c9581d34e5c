// Writes a Project as a project TOML file (format: projects/README.md) that
// read_project reads back to the same Project: every field the reader reads is
// written, and angles are written as the shortest degree value whose
// conversion gives back the same radians, so load -> save -> load is exact
// (apart from source line numbers). Exactness holds for every angle that came
// from degrees (read from a file, or edited in degrees); an arbitrary radian
// value may come back an ulp away, as not every double is a converted degree.
//
// Comments, key order and formatting of the original file are NOT preserved:
// the project is regenerated from the model (toml++, which the reader uses,
// drops comments when parsing).
#pragma once

#include <filesystem>
#include <string>

#include "engine/model/project.h"

namespace squama {

// The project as TOML text.
std::string project_to_toml(const Project& project);

// Writes project_to_toml(project) atomically; UserError naming the path on failure.
void write_project(const Project& project, const std::filesystem::path& file);

}  // namespace squama
