#include "engine/scale/scale_library.h"

#include <fmt/format.h>

#include <algorithm>

#include "engine/io/did_you_mean.h"
#include "engine/io/toml_table.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

FrictionProfile read_profile(TomlTable& t, const std::string& key, bool positive) {
  std::vector<double> v = t.numbers_fixed(key, kProfilePoints);
  FrictionProfile p{};
  for (int k = 0; k < kProfilePoints; ++k) {
    bool ok = positive ? v[k] > 0 : v[k] >= 0;
    if (ok && v[k] > 10.0)
      t.fail(key, fmt::format("coefficient {} (at {} deg) must be at most 10 (got {}): no real scale grips harder", k + 1,
                              45 * k, v[k]));
    if (!ok)
      t.fail(key, fmt::format("coefficient {} (at {} deg) must be {} 0 (got {})", k + 1, 45 * k,
                              positive ? ">" : ">=", v[k]));
    p[k] = v[k];
  }
  return p;
}

}  // namespace

ScaleType read_scale_file(const fs::path& file) {
  return read_scale_text(read_file(file), file);
}

ScaleType read_scale_text(const std::string& text, const fs::path& file) {
  toml::table root = parse_toml_text(text, file.string());
  TomlTable t(root, file.string(), "");
  ScaleType s;
  s.source_file = file.string();
  s.id = t.string("id");
  if (s.id.empty()) t.fail("id", "must not be empty");
  s.description = t.string_or("description", "");
  s.mu = read_profile(t, "mu", true);
  if (t.has("mu_std")) s.mu_std = read_profile(t, "mu_std", false);
  std::vector<double> fp = t.numbers_fixed("footprint_mm", 2);
  if (!(fp[0] > 0 && fp[1] > 0))
    t.fail("footprint_mm", fmt::format("both sides must be > 0 (got [{}, {}])", fp[0], fp[1]));
  s.footprint_length_mm = fp[0];
  s.footprint_width_mm = fp[1];
  s.mesh = t.string_or("mesh", "");
  s.material = t.string_or("material", "");
  s.provenance = t.choice_or("provenance", {"nominal", "measured"}, "nominal");
  s.measurements = t.string_or("measurements", "");
  if (s.provenance == "measured" && s.measurements.empty())
    t.fail("measurements", "a measured scale must name its raw measurement file");
  t.finish();
  s.polygon = make_friction_polygon(s.mu);
  return s;
}

ScaleLibrary ScaleLibrary::load(const fs::path& dir) {
  ScaleLibrary lib;
  lib.dir_ = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw UserError(fmt::format("{}: scale library directory not found", dir.string()));
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    ScaleType s = read_scale_file(f);
    if (lib.find(s.id))
      throw_user_error(f.string(), 0, "id",
                       fmt::format("duplicate scale id '{}' (also in {})", s.id,
                                   lib.at(s.id).source_file));
    lib.add(std::move(s));
  }
  return lib;
}

void ScaleLibrary::add(ScaleType scale) {
  std::string id = scale.id;
  scales_[id] = std::move(scale);
}

const ScaleType* ScaleLibrary::find(const std::string& id) const {
  auto it = scales_.find(id);
  return it == scales_.end() ? nullptr : &it->second;
}

const ScaleType& ScaleLibrary::at(const std::string& id) const {
  if (const ScaleType* s = find(id)) return *s;
  throw UserError(fmt::format("unknown scale type '{}'{}; available: {}", id,
                              did_you_mean(id, ids()), quoted_list(ids())));
}

std::vector<std::string> ScaleLibrary::ids() const {
  std::vector<std::string> out;
  for (const auto& [id, s] : scales_) out.push_back(id);
  return out;
}

}  // namespace squama
