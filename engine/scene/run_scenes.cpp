#include "engine/scene/run_scenes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/io/run_folder.h"
#include "engine/scene/band_chart.h"
#include "engine/scene/curves_scene.h"
#include "engine/util/user_error.h"

namespace squama::scene {

namespace {

bool has_data(const CsvTable& t, int c) {
  for (const auto& row : t.rows)
    if (std::isfinite(row[c])) return true;
  return false;
}

}  // namespace

Vec2 run_curves_offset(int index, int count) {
  const int columns = count > 2 ? 2 : 1;
  return {kChartColumnStride * (index % columns), -kChartStride * (index / columns)};
}

namespace {

bool is_batch_curves(const CsvTable& t) {
  const int project = t.column("project"), method = t.column("method");
  return project >= 0 && method >= 0 && !t.numeric[project] && !t.numeric[method] &&
         t.column("control_steps") >= 0 && t.columns.size() >= 6 &&
         t.columns[4].ends_with("_mean") && t.columns[5].ends_with("_std");
}

Scene batch_curves_scene(const CsvTable& t, const std::string& title) {
  const int project = t.column("project"), method = t.column("method"),
            steps = t.column("control_steps");
  const std::string metric = t.columns[4].substr(0, t.columns[4].size() - 5);
  std::vector<std::string> projects;
  for (int r = 0; r < static_cast<int>(t.rows.size()); ++r)
    if (std::find(projects.begin(), projects.end(), t.text(r, project)) == projects.end())
      projects.push_back(t.text(r, project));
  Scene out;
  out.title = title.empty() ? t.file : title;
  for (size_t p = 0; p < projects.size(); ++p) {
    std::vector<BandSeries> series;
    for (int r = 0; r < static_cast<int>(t.rows.size()); ++r) {
      if (t.text(r, project) != projects[p]) continue;
      const std::string& m = t.text(r, method);
      if (series.empty() || series.back().name != m) series.push_back({m, {}, {}, {}});
      series.back().x.push_back(t.rows[r][steps]);
      series.back().mean.push_back(t.rows[r][4]);
      series.back().std.push_back(t.rows[r][5]);
    }
    const std::string chart = fmt::format("{}: {} (mean ± std over seeds)", projects[p], metric);
    append(out,
           band_chart_scene(series, "control steps",
                            p == 0 && !title.empty() ? title + ": " + chart : chart),
           {0.0, -kChartStride * static_cast<double>(p)});
  }
  if (projects.empty()) throw UserError(t.file + ": no batch curves to plot (no rows)");
  return out;
}

}  // namespace

Scene run_curves_scene(const CsvTable& t, const std::string& title) {
  if (is_batch_curves(t)) return batch_curves_scene(t, title);
  // A method comparison (best_so_far.csv): every <method>_mean on one chart.
  std::vector<int> means;
  for (int c = 0; c < static_cast<int>(t.columns.size()); ++c)
    if (c > 0 && t.numeric[c] && t.columns[c].size() > 5 && t.columns[c].ends_with("_mean"))
      means.push_back(c);
  if (!means.empty())
    return curves_scene(t, 0, means, (title.empty() ? t.file : title) + ": mean best score so far");
  const std::vector<int> columns = numeric_columns_except(t, 0);
  if (columns.empty()) return curves_scene(t, 0, columns, title);  // throws, naming the file
  Scene out;
  out.title = title.empty() ? t.file : title;
  const int n = static_cast<int>(columns.size());
  for (int i = 0; i < n; ++i) {
    const std::string name = t.columns[columns[i]];
    Scene s = curves_scene(t, 0, {columns[i]}, i == 0 ? out.title + ": " + name : name, i);
    append(out, s, run_curves_offset(i, n));
  }
  return out;
}

Scene design_history_scene(const CsvTable& t, const std::string& title) {
  const int x = t.column("iteration") >= 0 ? t.column("iteration") : 0;
  struct Chart {
    std::string title;
    std::vector<int> columns;
  };
  std::vector<Chart> charts = {{"orientation (deg)", orientation_columns(t)},
                               {"score", {t.column("score")}},
                               {"trust-region side [deg]", {t.column("tr_side_deg")}}};
  Scene out;
  out.title = title.empty() ? t.file : title;
  int placed = 0;
  for (Chart& c : charts) {
    std::erase_if(c.columns, [&](int col) { return col < 0 || col == x || !has_data(t, col); });
    if (c.columns.empty()) continue;
    Scene s = curves_scene(t, x, c.columns, placed == 0 ? out.title + ": " + c.title : c.title);
    append(out, s, {0.0, -kChartStride * placed});
    ++placed;
  }
  if (placed == 0)
    throw UserError(t.file +
                    ": no design history to plot (expected columns iteration, score, "
                    "<link>_deg..., tr_side_deg)");
  return out;
}

}  // namespace squama::scene
