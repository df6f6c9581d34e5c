// A design file: the scale orientation of every link, as JSON
//   {"orientation_deg": [d_0, d_1, ...]}   one finite number per link, in link order.
// Other keys (e.g. an optimizer's "objective" or "iteration") are allowed and ignored.
// "orientation_rad" (optional, written by squama) holds the same design in
// exact radians, as evaluated: when present it is used (it must agree with
// orientation_deg to 1e-6 deg), so a recorded score reproduces bit for bit.
#pragma once

#include <string>
#include <vector>

#include "engine/model/project.h"

namespace squama {

// Orientations [rad] wrapped to [0, 2pi), one per link of `project`. Throws
// UserError naming the file (and line for JSON syntax errors) when the file is
// missing, not JSON, lacks orientation_deg, has the wrong count or a non-finite value.
std::vector<double> read_design_file(const std::string& file, const Project& project);

// Replaces project.design.orientation with the file's.
void apply_design_file(const std::string& file, Project& project);

// The design file text for `orientation` [rad], with the link names alongside.
std::string design_file_json(const Project& project, const std::vector<double>& orientation);

}  // namespace squama
