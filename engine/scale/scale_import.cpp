#include "engine/scale/scale_import.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

constexpr double kMaxGapDeg = 135.0;
const std::vector<std::string> kColumns = {"direction_deg", "normal_load_n", "friction_force_n", "trial"};

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream ss(row);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(trim(field));
  if (!row.empty() && row.back() == ',') out.push_back("");
  return out;
}

bool parse_number(const std::string& s, double& out) {
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty() && std::isfinite(out);
}

struct Trial {
  double mu;
  int line;
  std::string label;
};

// All errors in one message, at most 50 of them (a message a person reads,
// not megabytes) and how many more there were.
[[noreturn]] void throw_errors(std::vector<std::string> errors, const std::string& file) {
  constexpr size_t kShown = 50;
  const size_t more = errors.size() > kShown ? errors.size() - kShown : 0;
  errors.resize(std::min(errors.size(), kShown));
  if (more > 0) errors.push_back(fmt::format("{}: and {} more errors", file, more));
  throw UserError(fmt::format("{}", fmt::join(errors, "\n")));
}

}  // namespace

std::vector<DirectionStats> read_measurements(const std::string& file) {
  std::stringstream in(read_file(file));
  std::vector<std::string> errors;
  auto error = [&](int line, const std::string& field, const std::string& msg) {
    errors.push_back(located(file, line, field, msg));
  };
  std::map<std::string, size_t> column;
  std::map<double, std::vector<Trial>> by_direction;
  std::map<std::pair<double, std::string>, int> first_line;  // (direction, trial) -> line: duplicates in O(log n)
  std::string row;
  int line = 0;
  size_t fields = 0;
  while (std::getline(in, row)) {
    ++line;
    std::string t = trim(row);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> f = split(t);
    if (column.empty()) {
      for (size_t i = 0; i < f.size(); ++i)
        if (!column.emplace(f[i], i).second) error(line, f[i], "duplicate column");
      for (const auto& c : kColumns)
        if (!column.count(c))
          error(line, c, fmt::format("missing column; the header needs {}", fmt::join(kColumns, ",")));
      if (!errors.empty()) throw_errors(errors, file);
      fields = f.size();
      continue;
    }
    if (f.size() != fields) {
      error(line, "", fmt::format("has {} fields, the header has {}", f.size(), fields));
      continue;
    }
    double dir = 0, load = 0, force = 0;
    bool ok = true;
    auto number = [&](const std::string& name, double& v) {
      if (parse_number(f[column[name]], v)) return true;
      error(line, name, fmt::format("'{}' is not a finite number", f[column[name]]));
      return ok = false;
    };
    number("direction_deg", dir);
    if (number("normal_load_n", load) && load <= 0)
      ok = false, error(line, "normal_load_n", fmt::format("must be > 0 N (got {})", load));
    if (number("friction_force_n", force) && force <= 0)
      ok = false, error(line, "friction_force_n", fmt::format("must be > 0 N, a magnitude (got {})", force));
    if (ok && force / load > 10.0)
      ok = false, error(line, "friction_force_n",
                        fmt::format("friction / normal = {:.4g} is above 10 (a scale library coefficient is at most 10)",
                                    force / load));
    const std::string& label = f[column["trial"]];
    if (label.empty()) ok = false, error(line, "trial", "must not be empty");
    if (!ok) continue;
    double key = std::fmod(std::round(std::fmod(dir, 360.0) * 1e6) / 1e6 + 360.0, 360.0);
    const auto [at, fresh] = first_line.emplace(std::make_pair(key, label), line);
    if (!fresh) {
      error(line, "trial", fmt::format("trial '{}' at {} deg already given on line {}", label, key, at->second));
      continue;
    }
    by_direction[key].push_back({force / load, line, label});
  }
  if (column.empty()) error(0, "", fmt::format("empty; expected the header {}", fmt::join(kColumns, ",")));
  std::vector<DirectionStats> out;
  for (const auto& [dir, trials] : by_direction) {
    if (trials.size() < 2) {
      error(trials.front().line, "trial", fmt::format("direction {} deg has only 1 trial; need at least 2", dir));
      continue;
    }
    DirectionStats s{dir, 0.0, 0.0, int(trials.size())};
    for (const Trial& t : trials) s.mu += t.mu / trials.size();
    for (const Trial& t : trials) s.mu_std += (t.mu - s.mu) * (t.mu - s.mu) / (trials.size() - 1);
    s.mu_std = std::sqrt(s.mu_std);
    out.push_back(s);
  }
  if (errors.empty()) {
    if (out.size() < 3)
      error(0, "direction_deg", fmt::format("{} distinct directions; need at least 3 covering the circle", out.size()));
    for (size_t i = 0; i < out.size() && out.size() >= 3; ++i) {
      double a = out[i].direction_deg, b = out[(i + 1) % out.size()].direction_deg;
      double gap = i + 1 < out.size() ? b - a : b + 360.0 - a;
      if (gap > kMaxGapDeg)
        error(0, "direction_deg", fmt::format("no measurement between {} and {} deg (a {} deg gap; at most {} allowed)",
                                              a, b, gap, kMaxGapDeg));
    }
  }
  if (!errors.empty()) throw_errors(errors, file);
  return out;
}

FrictionProfile profile_from_measurements(const std::vector<DirectionStats>& d, bool use_std) {
  FrictionProfile p{};
  auto value = [&](size_t i) { return use_std ? d[i].mu_std : d[i].mu; };
  for (int k = 0; k < kProfilePoints; ++k) {
    double theta = 45.0 * k;
    // Neighbours on the circle: the last direction <= theta and the next one after it.
    size_t hi = 0;
    while (hi < d.size() && d[hi].direction_deg <= theta + 1e-6) ++hi;
    size_t lo = (hi + d.size() - 1) % d.size();
    hi %= d.size();
    double a = d[lo].direction_deg, b = d[hi].direction_deg;
    double span = std::fmod(b - a + 360.0, 360.0), off = std::fmod(theta - a + 360.0, 360.0);
    if (off < 1e-6 || span < 1e-6) {
      p[k] = value(lo);
      continue;
    }
    double w = off / span;
    p[k] = (1 - w) * value(lo) + w * value(hi);
  }
  return p;
}

std::string measured_scale_toml(const ScaleImport& s, const std::vector<DirectionStats>& d) {
  int trials = 0;
  for (const auto& x : d) trials += x.trials;
  std::string description = !s.description.empty() ? s.description
      : fmt::format("measured: {} directions, {} trials (squama scales import)", d.size(), trials);
  auto list = [](const FrictionProfile& p) {
    std::vector<std::string> v;
    for (double x : p) v.push_back(fmt::format("{:.6g}", x));
    return fmt::format("[{}]", fmt::join(v, ", "));
  };
  auto quoted = [](const std::string& x) {  // a TOML basic string: quotes, backslashes and control characters escaped
    std::string out = "\"";
    for (char c : x) {
      if (c == '"' || c == '\\') out += std::string("\\") + c;
      else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += fmt::format("\\u{:04X}", static_cast<unsigned char>(c));
      else out += c;
    }
    return out + "\"";
  };
  return fmt::format(
      "# Scale type '{}' (format: scales/README.md), written by `squama scales import`.\n"
      "# mu: mean of friction/normal per direction; mu_std: sample std (n - 1); profile points\n"
      "# between measured directions are linearly interpolated on the circle.\n"
      "id = {}\ndescription = {}\nmu = {}\nmu_std = {}\nfootprint_mm = [{}, {}]\n"
      "provenance = \"measured\"\nmeasurements = {}\n{}{}",
      s.id, quoted(s.id), quoted(description), list(profile_from_measurements(d, false)),
      list(profile_from_measurements(d, true)), s.footprint_length_mm, s.footprint_width_mm,
      quoted(s.measurements), s.mesh.empty() ? "" : "mesh = " + quoted(s.mesh) + "\n",
      s.material.empty() ? "" : "material = " + quoted(s.material) + "\n");
}

}  // namespace squama
