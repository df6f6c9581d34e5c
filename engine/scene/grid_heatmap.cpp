#include "engine/scene/grid_heatmap.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/scene/curves_scene.h"
#include "engine/scene/palette.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"

namespace squama::scene {

namespace {

// Light yellow (low) through teal to dark blue (high).
Color heat(double t) {
  const Color stops[] = {{255, 247, 188, 255}, {65, 182, 196, 255}, {12, 44, 132, 255}};
  t = std::clamp(t, 0.0, 1.0) * 2.0;
  const int i = std::min(1, static_cast<int>(t));
  const double f = t - i;
  auto mix = [&](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
  };
  return {mix(stops[i].r, stops[i + 1].r), mix(stops[i].g, stops[i + 1].g),
          mix(stops[i].b, stops[i + 1].b), 255};
}

}  // namespace

Scene grid_heatmap_scene(const Project& p, const std::vector<std::vector<double>>& designs,
                         const std::vector<double>& scores, long best, double step,
                         const std::string& label) {
  std::vector<int> free;
  for (size_t i = 0; i < p.links.size(); ++i)
    if (!(i < p.design.frozen.size() && p.design.frozen[i])) free.push_back(static_cast<int>(i));
  if (free.empty() || best < 0 || scores.empty())
    throw UserError(p.source_file + ": no grid scores to draw");
  const std::vector<double>& top = designs[static_cast<size_t>(best)];
  const int a = free[0], b = free.size() > 1 ? free[1] : -1;
  // The slice: every other free link at the best design's value.
  auto in_slice = [&](const std::vector<double>& d) {
    for (size_t k = 2; k < free.size(); ++k)
      if (std::abs(d[static_cast<size_t>(free[k])] - top[static_cast<size_t>(free[k])]) > 1e-9)
        return false;
    return true;
  };
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t k = 0; k < designs.size() && k < scores.size(); ++k)
    if (in_slice(designs[k]) && std::isfinite(scores[k]))
      lo = std::min(lo, scores[k]), hi = std::max(hi, scores[k]);
  const std::vector<double> quarter = {0.0, 90.0, 180.0, 270.0, 360.0};
  const ChartAxes axes{0.0,     360.0,
                       0.0,     b >= 0 ? 360.0 : 1.0,
                       quarter, b >= 0 ? quarter : std::vector<double>{0.0, 1.0}};
  Scene s;
  const std::string slice = free.size() > 2 ? " (other links at the best)" : "";
  s.title =
      b >= 0 ? fmt::format("{}: {} over {} x {}{}", p.name, label,
                           p.links[static_cast<size_t>(a)].name,
                           p.links[static_cast<size_t>(b)].name, slice)
             : fmt::format("{}: {} over {}", p.name, label, p.links[static_cast<size_t>(a)].name);
  const double w = rad_to_deg(step);
  for (size_t k = 0; k < designs.size() && k < scores.size(); ++k) {
    if (!in_slice(designs[k])) continue;
    const double x = rad_to_deg(designs[k][static_cast<size_t>(a)]);
    const double y = b >= 0 ? rad_to_deg(designs[k][static_cast<size_t>(b)]) : 0.0;
    const Vec2 p0 = axes.to_chart(x, y), p1 = axes.to_chart(x + w, b >= 0 ? y + w : 1.0);
    const Color c = std::isfinite(scores[k]) ? heat(hi > lo ? (scores[k] - lo) / (hi - lo) : 0.5)
                                             : Color{160, 160, 160, 255};
    s.boxes.push_back({0.5 * (p0 + p1), 0.0, 0.5 * Vec2{p1.x - p0.x, p1.y - p0.y}, c, c, 0.0f});
  }
  const double bx = rad_to_deg(top[static_cast<size_t>(a)]) + 0.5 * w;
  const double by = b >= 0 ? rad_to_deg(top[static_cast<size_t>(b)]) + 0.5 * w : 0.5;
  s.circles.push_back({axes.to_chart(bx, by), 0.03, {0, 0, 0, 0}, {214, 39, 40, 255}, 2.5f});
  draw_chart_axes(s, axes);
  s.labels.push_back({{0.5 * kPlotWidth, -0.14},
                      p.links[static_cast<size_t>(a)].name + " orientation (deg)",
                      palette::ink,
                      Align::center,
                      13.0f});
  if (b >= 0)
    s.labels.push_back({{-0.16, 0.5 * kPlotHeight},
                        p.links[static_cast<size_t>(b)].name + " (deg)",
                        palette::ink,
                        Align::right,
                        13.0f});
  s.labels.push_back(
      {{0.5 * kPlotWidth, kPlotHeight + 0.07}, s.title, palette::ink, Align::center, 14.0f});
  // The colour key: low to high.
  for (int i = 0; i < 10; ++i)
    s.boxes.push_back({{kPlotWidth + 0.08, 0.1 * i + 0.05},
                       0.0,
                       {0.03, 0.05},
                       heat(i / 9.0),
                       heat(i / 9.0),
                       0.0f});
  s.labels.push_back(
      {{kPlotWidth + 0.13, 0.05}, fmt::format("{:.4g}", lo), palette::ink, Align::left, 12.0f});
  s.labels.push_back(
      {{kPlotWidth + 0.13, 0.95}, fmt::format("{:.4g}", hi), palette::ink, Align::left, 12.0f});
  s.extent = {{-0.4, -0.2}, {kPlotWidth + 0.35, kPlotHeight + 0.12}};
  return s;
}

}  // namespace squama::scene
