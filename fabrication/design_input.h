// A design file for `squama fabricate --design`: JSON
//   {"orientation_deg": [d_1, ..., d_n]}
// one scale orientation per link, in degrees counter-clockwise from the
// link's +x (other keys are ignored, so a run's best-design file can be passed).
#pragma once

#include <filesystem>
#include <vector>

#include "engine/model/project.h"

namespace squama::fab {

// Orientations in radians wrapped to [0, 2pi). Throws UserError naming the
// file and field (malformed JSON, missing key, wrong count, non-finite value).
std::vector<double> read_design_orientation(const std::filesystem::path& file, const Project& project);

}  // namespace squama::fab
