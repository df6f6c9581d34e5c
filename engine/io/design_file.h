// Design files: JSON {"orientation_deg": [d_1, ..., d_k]}, one orientation per
// link in link order (what `squama simulate --design` reads and the design
// methods write).
#pragma once

#include <string>
#include <vector>

#include "engine/model/project.h"

namespace squama {

// Orientations [rad, wrapped to [0, 2pi)] from a design file, checked against
// the project's link count. Throws UserError naming the file and field.
std::vector<double> read_design_file(const std::string& file, const Project& project);

// Replaces project.design.orientation with the file's.
void apply_design_file(const std::string& file, Project& project);

// {"orientation_deg": [...], "links": [...]} for a design (radians in).
std::string design_file_json(const Project& project, const std::vector<double>& orientation);

}  // namespace squama
