#include "engine/scene/curves_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/scene/palette.h"
#include "engine/scene/ticks.h"
#include "engine/util/user_error.h"

namespace squama::scene {

namespace {

void range_of(const CsvTable& t, int c, double& lo, double& hi) {
  for (const auto& row : t.rows)
    if (std::isfinite(row[c])) {
      lo = std::min(lo, row[c]);
      hi = std::max(hi, row[c]);
    }
}

void add_ticks(Scene& s, bool x_axis, const ChartAxes& a) {
  const std::vector<double>& ticks = x_axis ? a.x_ticks : a.y_ticks;
  double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (double v : ticks) {
    Vec2 p = x_axis ? a.to_chart(v, a.y_lo) : a.to_chart(a.x_lo, v);
    Vec2 far = x_axis ? Vec2{p.x, kPlotHeight} : Vec2{kPlotWidth, p.y};
    s.polylines.push_back({{p, far}, palette::grid, 1.0f});
    Vec2 tick_end = x_axis ? p - Vec2{0, 0.02} : p - Vec2{0.02, 0};
    s.polylines.push_back({{p, tick_end}, palette::ink, 1.0f});
    if (x_axis)
      s.labels.push_back(
          {p - Vec2{0, 0.06}, tick_label(v, step), palette::ink, Align::center, 13.0f});
    else
      s.labels.push_back(
          {p - Vec2{0.035, 0}, tick_label(v, step), palette::ink, Align::right, 13.0f});
  }
}

}  // namespace

ChartAxes chart_axes(const CsvTable& t, int xc, const std::vector<int>& ycs) {
  const double inf = std::numeric_limits<double>::infinity();
  double xlo = inf, xhi = -inf, ylo = inf, yhi = -inf;
  range_of(t, xc, xlo, xhi);
  for (int c : ycs) range_of(t, c, ylo, yhi);
  return axes_for_ranges(xlo, xhi, ylo, yhi);
}

ChartAxes axes_for_ranges(double xlo, double xhi, double ylo, double yhi) {
  if (!std::isfinite(xlo) || !std::isfinite(xhi)) xlo = 0, xhi = 1;
  if (!std::isfinite(ylo) || !std::isfinite(yhi)) ylo = 0, yhi = 1;
  std::vector<double> xt = nice_ticks(xlo, xhi, 6), yt = nice_ticks(ylo, yhi, 5);
  return {xt.front(), xt.back(), yt.front(), yt.back(), xt, yt};
}

void draw_chart_axes(Scene& s, const ChartAxes& a) {
  add_ticks(s, true, a);
  add_ticks(s, false, a);
  s.polylines.push_back({{{0, kPlotHeight}, {0, 0}, {kPlotWidth, 0}}, palette::ink, 1.5f});
}

std::vector<int> numeric_columns_except(const CsvTable& t, int xc) {
  std::vector<int> out;
  for (int c = 0; c < static_cast<int>(t.columns.size()); ++c)
    if (c != xc && t.numeric[c]) out.push_back(c);
  return out;
}

Scene curves_scene(const CsvTable& t, int xc, const std::vector<int>& ycs, const std::string& title,
                   int first_colour) {
  const int n = static_cast<int>(t.columns.size());
  if (xc < 0 || xc >= n) throw UserError(t.file + ": no x column to plot");
  if (ycs.empty())
    throw UserError(t.file + ": no numeric column to plot against '" + t.columns[xc] + "'");
  for (int c : ycs)
    if (c < 0 || c >= n) throw UserError(t.file + ": column index out of range");
  Scene s;
  s.title = title.empty() ? t.file : title;
  ChartAxes a = chart_axes(t, xc, ycs);
  draw_chart_axes(s, a);
  for (size_t i = 0; i < ycs.size(); ++i) {
    Color c = palette::series(first_colour + static_cast<int>(i));
    Polyline line{{}, c, 2.0f};
    auto flush = [&] {
      if (line.points.size() > 1) s.polylines.push_back(line);
      line.points.clear();
    };
    for (const auto& row : t.rows) {
      if (std::isfinite(row[xc]) && std::isfinite(row[ycs[i]]))
        line.points.push_back(a.to_chart(row[xc], row[ycs[i]]));
      else
        flush();  // a gap where a cell is missing
    }
    if (line.points.size() == 1) s.circles.push_back({line.points[0], 0.008, c, c, 1.0f});
    flush();
    if (ycs.size() == 1) continue;  // the title names the only series
    Vec2 key{kPlotWidth + 0.05, kPlotHeight - 0.06 * static_cast<double>(i)};
    s.polylines.push_back({{key, key + Vec2{0.06, 0}}, c, 3.0f});
    s.labels.push_back({key + Vec2{0.08, 0}, t.columns[ycs[i]], palette::ink, Align::left, 13.0f});
  }
  s.labels.push_back(
      {{0.5 * kPlotWidth, -0.14}, t.columns[xc], palette::ink, Align::center, 13.0f});
  s.labels.push_back(
      {{0.5 * kPlotWidth, kPlotHeight + 0.07}, s.title, palette::ink, Align::center, 14.0f});
  size_t longest = 0;  // legend labels, about 0.025 chart units per character at common sizes
  for (int c : ycs) longest = std::max(longest, t.columns[c].size());
  const double legend =
      ycs.size() > 1 ? std::max(0.45, 0.13 + 0.025 * static_cast<double>(longest)) : 0.08;
  s.extent = {{-0.22, -0.2}, {kPlotWidth + legend, kPlotHeight + 0.12}};
  return s;
}

}  // namespace squama::scene
