#include "engine/scene/band_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/scene/curves_scene.h"
#include "engine/scene/palette.h"
#include "engine/util/user_error.h"

namespace squama::scene {

namespace {

bool finite_point(const BandSeries& s, size_t k) {
  return std::isfinite(s.x[k]) && std::isfinite(s.mean[k]) && std::isfinite(s.std[k]);
}

}  // namespace

Scene band_chart_scene(const std::vector<BandSeries>& series, const std::string& x_label,
                       const std::string& title) {
  const double inf = std::numeric_limits<double>::infinity();
  double xlo = inf, xhi = -inf, ylo = inf, yhi = -inf;
  for (const BandSeries& s : series)
    for (size_t k = 0; k < s.x.size(); ++k)
      if (finite_point(s, k)) {
        xlo = std::min(xlo, s.x[k]);
        xhi = std::max(xhi, s.x[k]);
        ylo = std::min(ylo, s.mean[k] - s.std[k]);
        yhi = std::max(yhi, s.mean[k] + s.std[k]);
      }
  if (!std::isfinite(xlo))
    throw UserError(title + ": nothing to plot (no series has a finite point)");
  if (xhi == xlo) xhi = xlo + 1.0;
  if (yhi == ylo) yhi = ylo + 1.0;
  const ChartAxes a = axes_for_ranges(xlo, xhi, ylo, yhi);
  Scene out;
  out.title = title;
  draw_chart_axes(out, a);
  size_t longest = 0;
  std::vector<Polyline> lines;  // drawn after every band, so no band covers a mean
  for (size_t i = 0; i < series.size(); ++i) {
    const BandSeries& s = series[i];
    const Color c = palette::series(static_cast<int>(i));
    const Color shade{c.r, c.g, c.b, 60};
    std::vector<size_t> points;
    for (size_t k = 0; k < s.x.size(); ++k)
      if (finite_point(s, k)) points.push_back(k);
    Polyline line{{}, c, 2.0f};
    for (size_t j = 0; j < points.size(); ++j) {
      const size_t k = points[j];
      line.points.push_back(a.to_chart(s.x[k], s.mean[k]));
      if (j == 0) continue;
      const size_t p = points[j - 1];
      // The band between two points: a trapezoid with vertical sides (convex,
      // so it fills as one polygon).
      const Vec2 lo0 = a.to_chart(s.x[p], s.mean[p] - s.std[p]),
                 hi0 = a.to_chart(s.x[p], s.mean[p] + s.std[p]);
      const Vec2 lo1 = a.to_chart(s.x[k], s.mean[k] - s.std[k]),
                 hi1 = a.to_chart(s.x[k], s.mean[k] + s.std[k]);
      out.polylines.push_back({{lo0, lo1, hi1, hi0}, Color{0, 0, 0, 0}, 0.0f, true, shade});
    }
    if (line.points.size() == 1) out.circles.push_back({line.points[0], 0.008, c, c, 1.0f});
    if (line.points.size() > 1) lines.push_back(line);
    const Vec2 key{kPlotWidth + 0.05, kPlotHeight - 0.06 * static_cast<double>(i)};
    out.polylines.push_back({{key, key + Vec2{0.06, 0}}, c, 3.0f});
    out.labels.push_back({key + Vec2{0.08, 0}, s.name, palette::ink, Align::left, 13.0f});
    longest = std::max(longest, s.name.size());
  }
  out.polylines.insert(out.polylines.end(), lines.begin(), lines.end());
  out.labels.push_back({{0.5 * kPlotWidth, -0.14}, x_label, palette::ink, Align::center, 13.0f});
  out.labels.push_back(
      {{0.5 * kPlotWidth, kPlotHeight + 0.07}, title, palette::ink, Align::center, 14.0f});
  out.extent = {{-0.22, -0.2},
                {kPlotWidth + std::max(0.45, 0.13 + 0.025 * static_cast<double>(longest)),
                 kPlotHeight + 0.12}};
  return out;
}

}  // namespace squama::scene
