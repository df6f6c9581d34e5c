#include "engine/io/design_file.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

std::vector<double> read_design_file(const std::string& file, const Project& p) {
  std::string text = read_file(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw UserError(fmt::format("{}: invalid JSON at byte {}: {}", file, e.byte, e.what()));
  }
  if (!j.is_object() || !j.contains("orientation_deg"))
    throw UserError(fmt::format("{}: orientation_deg: missing; a design file is "
                                "{{\"orientation_deg\": [one angle per link]}}",
                                file));
  const nlohmann::json& o = j["orientation_deg"];
  if (!o.is_array())
    throw UserError(fmt::format("{}: orientation_deg: expected an array of numbers", file));
  if (o.size() != p.links.size())
    throw UserError(fmt::format("{}: orientation_deg: has {} values but project '{}' has {} links",
                                file, o.size(), p.name, p.links.size()));
  std::vector<double> out;
  for (size_t i = 0; i < o.size(); ++i) {
    if (!o[i].is_number() || !std::isfinite(o[i].get<double>()))
      throw UserError(fmt::format("{}: orientation_deg[{}]: expected a finite number (link '{}')",
                                  file, i, p.links[i].name));
    out.push_back(wrap_two_pi(deg_to_rad(o[i].get<double>())));
  }
  return out;
}

void apply_design_file(const std::string& file, Project& p) { p.design.orientation = read_design_file(file, p); }

std::string design_file_json(const Project& p, const std::vector<double>& orientation) {
  nlohmann::json j;
  std::vector<double> deg;
  for (double d : orientation) deg.push_back(rad_to_deg(d));
  j["orientation_deg"] = deg;
  std::vector<std::string> names;
  for (const Link& l : p.links) names.push_back(l.name);
  j["links"] = names;
  return j.dump(2) + "\n";
}

}  // namespace squama
