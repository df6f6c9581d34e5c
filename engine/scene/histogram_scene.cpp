#include "engine/scene/histogram_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/scene/curves_scene.h"
#include "engine/scene/palette.h"
#include "engine/util/user_error.h"

namespace squama::scene {

Scene histogram_scene(const std::vector<double>& values, int bins,
                      const std::vector<HistogramMarker>& markers, const std::string& x_label,
                      const std::string& title) {
  std::vector<double> v;
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  if (v.empty()) throw UserError(title + ": nothing to plot (no finite value)");
  bins = std::max(1, bins);
  double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
  for (const HistogramMarker& m : markers)
    if (std::isfinite(m.value)) lo = std::min(lo, m.value), hi = std::max(hi, m.value);
  if (hi == lo) lo -= 0.5, hi += 0.5;
  const double width = (hi - lo) / bins;
  std::vector<int> count(static_cast<size_t>(bins), 0);
  for (double x : v)
    ++count[static_cast<size_t>(std::min(bins - 1, static_cast<int>((x - lo) / width)))];
  const int most = *std::max_element(count.begin(), count.end());
  const ChartAxes a = axes_for_ranges(lo, hi, 0.0, static_cast<double>(most));
  Scene s;
  s.title = title;
  draw_chart_axes(s, a);
  for (int b = 0; b < bins; ++b) {
    if (count[static_cast<size_t>(b)] == 0) continue;
    const Vec2 p0 = a.to_chart(lo + b * width, 0.0),
               p1 = a.to_chart(lo + (b + 1) * width, count[static_cast<size_t>(b)]);
    s.boxes.push_back({0.5 * (p0 + p1), 0.0, 0.5 * Vec2{p1.x - p0.x, p1.y - p0.y},
                       palette::series(0), palette::ink, 1.0f});
  }
  for (size_t i = 0; i < markers.size(); ++i) {
    if (!std::isfinite(markers[i].value)) continue;
    const Color c = palette::series(static_cast<int>(i) + 1);
    const Vec2 bottom = a.to_chart(markers[i].value, 0.0);
    s.polylines.push_back({{bottom, {bottom.x, kPlotHeight}}, c, 2.5f});
    s.labels.push_back({{bottom.x + 0.01, kPlotHeight - 0.05 - 0.06 * static_cast<double>(i)},
                        fmt::format("{} {:.4g}", markers[i].name, markers[i].value),
                        c,
                        Align::left,
                        13.0f});
  }
  s.labels.push_back({{0.5 * kPlotWidth, -0.14}, x_label, palette::ink, Align::center, 13.0f});
  s.labels.push_back(
      {{0.5 * kPlotWidth, kPlotHeight + 0.07}, title, palette::ink, Align::center, 14.0f});
  s.extent = {{-0.22, -0.2}, {kPlotWidth + 0.1, kPlotHeight + 0.12}};
  return s;
}

}  // namespace squama::scene
