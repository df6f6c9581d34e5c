#include "engine/io/design_file.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/io/did_you_mean.h"
#include "engine/io/json_reader.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

// One finite number per link under `key`, converted by `to_rad`.
std::vector<double> read_angles(const JsonReader& doc, const std::string& key, const Project& project, double to_rad) {
  const JsonReader arr = doc[key];
  std::vector<std::string> names;
  for (const Link& l : project.links) names.push_back(l.name);
  if (!arr.raw().is_array() || arr.raw().size() != project.links.size())
    arr.fail(fmt::format("an array of {} numbers ({}), one per link of project '{}' ({}), in link order",
                         project.links.size(), to_rad == 1.0 ? "radians" : "degrees", project.name,
                         quoted_list(names)));
  std::vector<double> out;
  for (size_t i = 0; i < names.size(); ++i) {
    const double v = arr[i].number(-1e6, 1e6);
    out.push_back(to_rad == 1.0 ? wrap_two_pi(v) : wrap_two_pi(deg_to_rad(v)));
  }
  return out;
}

}  // namespace

std::vector<double> read_design_file(const std::string& file, const Project& project) {
  const nlohmann::json j = read_json_file(file);
  const JsonReader doc(file, j);
  const std::string key = "orientation_deg";
  if (!doc.has(key))
    throw_user_error(file, 0, key,
                     "missing; a design file is {\"orientation_deg\": [...]} with one angle per link");
  std::vector<double> out = read_angles(doc, key, project, kPi / 180.0);
  if (doc.has("orientation_rad")) {
    // The exact radians a search evaluated (degrees do not round-trip bit for
    // bit); they must describe the same design as the degrees.
    const std::vector<double> exact = read_angles(doc, "orientation_rad", project, 1.0);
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
