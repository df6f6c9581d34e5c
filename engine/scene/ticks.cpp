#include "engine/scene/ticks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace squama::scene {

double nice_step(double raw) {
  if (!(raw > 0) || !std::isfinite(raw)) return 1.0;
  double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw * (1 - 1e-9)) return m * p;
  return 10 * p;
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo)) {
    double pad = std::abs(lo) > 0 ? 0.5 * std::abs(lo) : 1.0;
    lo -= pad;
    hi += pad;
  }
  double step = nice_step((hi - lo) / std::max(count, 1));
  double first = std::floor(lo / step + 1e-9) * step;
  std::vector<double> ticks;
  for (double t = first; ticks.empty() || ticks.back() < hi - 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    if (ticks.size() > 1000) break;
  }
  return ticks;
}

std::string tick_label(double value, double step) {
  if (step >= 1e3 && std::abs(value) < 1e15) {  // thousands and millions: "20k", "1.2M"
    if (value == 0.0) return "0";
    const double unit = step >= 5e5 ? 1e6 : 1e3;  // by the step alone: one unit along an axis
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step / unit) + 1e-9)));
    return fmt::format("{:.{}f}{}", value / unit, decimals, unit == 1e6 ? "M" : "k");
  }
  double mag = std::max(std::abs(value), step);
  if (mag >= 1e5 || step < 1e-4) return fmt::format("{:.3g}", value);
  int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", value, decimals);
}

}  // namespace squama::scene
