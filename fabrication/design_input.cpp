#include "fabrication/design_input.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama::fab {

std::vector<double> read_design_orientation(const std::filesystem::path& file, const Project& project) {
  const std::string where = file.string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::parse_error& e) {
    throw_user_error(where, 0, "", fmt::format("not valid JSON (byte {}): {}", e.byte, e.what()));
  }
  if (!j.is_object() || !j.contains("orientation_deg"))
    throw_user_error(where, 0, "orientation_deg",
                     "missing; expected {\"orientation_deg\": [...]} with one angle per link");
  const nlohmann::json& o = j["orientation_deg"];
  const size_t n = project.links.size();
  if (!o.is_array() || o.size() != n)
    throw_user_error(where, 0, "orientation_deg",
                     fmt::format("expected an array of {} numbers (one per link of '{}'), got {}", n,
                                 project.name, o.is_array() ? std::to_string(o.size()) + " values" : o.type_name()));
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i) {
    if (!o[i].is_number() || !std::isfinite(o[i].get<double>()))
      throw_user_error(where, 0, fmt::format("orientation_deg[{}]", i),
                       fmt::format("must be a finite number of degrees (link '{}'), got {}",
                                   project.links[i].name, o[i].dump()));
    out[i] = wrap_two_pi(deg_to_rad(o[i].get<double>()));
  }
  return out;
}

}  // namespace squama::fab
