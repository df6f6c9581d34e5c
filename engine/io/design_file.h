// A design on its own: the per-link scale orientations, from a TOML file
// (`orientation_deg = [...]` at the top level or in a [design] table, so a
// project file works too) or a JSON file ({"orientation_deg": [...]}).
#pragma once

#include <string>
#include <vector>

namespace squama {

// Orientations in radians, wrapped to [0, 2pi). UserError (file, field) when
// the file is unreadable, the field is missing, or the count is not `links`.
std::vector<double> read_design_orientations(const std::string& file, size_t links);

}  // namespace squama
