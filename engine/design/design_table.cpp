#include "engine/design/design_table.h"

#include <fmt/format.h>

#include <cmath>

#include "engine/util/angles.h"

namespace squama {

std::string link_degree_header(const Project& p) {
  std::string out;
  for (const Link& l : p.links) out += "," + l.name + "_deg";
  return out;
}

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : std::string(); }

std::string degree_cells(const std::vector<double>& rad) {
  std::string out;
  for (double r : rad) out += "," + csv_number(rad_to_deg(r));
  return out;
}

std::string degrees_text(const std::vector<double>& rad, int decimals) {
  std::string out;
  for (double r : rad) out += fmt::format("{}{:.{}f}", out.empty() ? "" : ", ", rad_to_deg(r), decimals);
  return out;
}

}  // namespace squama
