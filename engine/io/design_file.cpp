#include "engine/io/design_file.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/io/toml_table.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

std::vector<double> from_json(const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::parse_error& e) {
    throw_user_error(file, 0, "", fmt::format("JSON syntax error: {}", e.what()));
  }
  const nlohmann::json* o = j.contains("orientation_deg") ? &j["orientation_deg"] : nullptr;
  if (!o && j.contains("design") && j["design"].contains("orientation_deg"))
    o = &j["design"]["orientation_deg"];
  if (!o || !o->is_array())
    throw_user_error(file, 0, "orientation_deg", "missing: expected an array of degrees, one per link");
  std::vector<double> deg;
  for (const auto& v : *o) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw_user_error(file, 0, "orientation_deg", "every entry must be a finite number");
    deg.push_back(v.get<double>());
  }
  return deg;
}

std::vector<double> from_toml(const std::string& file, size_t links) {
  toml::table doc = parse_toml_file(file);
  TomlTable root(doc, file, "");
  if (!root.has("orientation_deg")) {
    if (auto design = root.subtable("design"))
      if (design->has("orientation_deg")) return design->numbers_fixed("orientation_deg", links);
    throw_user_error(file, 0, "orientation_deg",
                     "missing: expected orientation_deg = [...] (degrees, one per link) at the top "
                     "level or in [design]");
  }
  return root.numbers_fixed("orientation_deg", links);
}

}  // namespace

std::vector<double> read_design_orientations(const std::string& file, size_t links) {
  bool json = file.size() >= 5 && file.substr(file.size() - 5) == ".json";
  std::vector<double> deg = json ? from_json(file) : from_toml(file, links);
  if (deg.size() != links)
    throw_user_error(file, 0, "orientation_deg",
                     fmt::format("has {} values but the robot has {} links", deg.size(), links));
  std::vector<double> rad;
  for (double d : deg) rad.push_back(wrap_two_pi(deg_to_rad(d)));
  return rad;
}

}  // namespace squama
