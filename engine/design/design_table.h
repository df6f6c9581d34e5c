// Pieces shared by the design tables (design_history.csv of `squama design`
// and `squama codesign`) and their progress lines: per-link degree columns,
// CSV numbers, and a short "a, b, c" list of angles.
#pragma once

#include <string>
#include <vector>

#include "engine/model/project.h"

namespace squama {

// ",<link>_deg" for every link, in link order.
std::string link_degree_header(const Project& project);
// %.10g; empty when not finite (a missing cell).
std::string csv_number(double v);
// "," + csv_number(degrees) for every angle [rad].
std::string degree_cells(const std::vector<double>& rad);
// "307, 313, 134" with `decimals` digits after the point.
std::string degrees_text(const std::vector<double>& rad, int decimals = 0);

}  // namespace squama
