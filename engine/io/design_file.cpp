#include "engine/io/design_file.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/io/did_you_mean.h"
#include "engine/io/json_file.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

// One finite number per link under `key`, converted by `to_rad`.
std::vector<double> read_angles(const std::string& file, const nlohmann::json& doc, const std::string& key,
                                const Project& project, double to_rad) {
  const nlohmann::json& arr = doc[key];
  const char* unit = to_rad == 1.0 ? "radians" : "degrees";
  if (!arr.is_array()) throw_user_error(file, 0, key, fmt::format("must be an array of numbers ({})", unit));
  std::vector<std::string> names;
  for (const Link& l : project.links) names.push_back(l.name);
  if (arr.size() != project.links.size())
    throw_user_error(file, 0, key,
                     fmt::format("has {} values but project '{}' has {} links ({}); give one "
                                 "orientation per link, in link order",
                                 arr.size(), project.name, project.links.size(), quoted_list(names)));
  std::vector<double> out;
  for (size_t i = 0; i < arr.size(); ++i) {
    std::string field = fmt::format("{}[{}] (link '{}')", key, i, names[i]);
    if (!arr[i].is_number()) throw_user_error(file, 0, field, fmt::format("must be a number (got {})", arr[i].dump()));
    double v = arr[i].get<double>();
    if (!std::isfinite(v) || std::abs(v) > 1e6) throw_user_error(file, 0, field, "must be finite, within +-1e6");
    out.push_back(to_rad == 1.0 ? wrap_two_pi(v) : wrap_two_pi(deg_to_rad(v)));
  }
  return out;
}

}  // namespace

std::vector<double> read_design_file(const std::string& file, const Project& project) {
  const std::string text = read_file(file);
  nlohmann::json doc = parse_json_text(file, text);
  const std::string key = "orientation_deg";
  if (!doc.is_object() || !doc.contains(key))
    throw_user_error(file, 0, key,
                     "missing; a design file is {\"orientation_deg\": [...]} with one angle per link");
  std::vector<double> out = read_angles(file, doc, key, project, kPi / 180.0);
  if (doc.contains("orientation_rad")) {
    // The exact radians a search evaluated (degrees do not round-trip bit for
    // bit); they must describe the same design as the degrees.
    const std::vector<double> exact = read_angles(file, doc, "orientation_rad", project, 1.0);
    for (size_t i = 0; i < out.size(); ++i)
      if (std::abs(wrap_pi(exact[i] - out[i])) > deg_to_rad(1e-6))
        throw_user_error(file, 0, fmt::format("orientation_rad[{}]", i),
                         fmt::format("{} rad is not orientation_deg[{}] = {} deg", exact[i], i, rad_to_deg(out[i])));
    out = exact;
  }
  return out;
}

void apply_design_file(const std::string& file, Project& project) {
  project.design.orientation = read_design_file(file, project);
}

std::string design_file_json(const Project& project, const std::vector<double>& orientation) {
  nlohmann::json j;
  std::vector<double> deg;
  for (double d : orientation) deg.push_back(rad_to_deg(d));
  j["orientation_deg"] = deg;
  j["orientation_rad"] = orientation;
  std::vector<std::string> names;
  for (const Link& l : project.links) names.push_back(l.name);
  j["links"] = names;
  return j.dump(2) + "\n";
}

}  // namespace squama
