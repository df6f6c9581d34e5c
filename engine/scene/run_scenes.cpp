#include "engine/scene/run_scenes.h"

#include <cmath>

#include "engine/io/run_folder.h"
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

Scene run_curves_scene(const CsvTable& t, const std::string& title) {
  // A method comparison (best_so_far.csv): every <method>_mean on one chart.
  std::vector<int> means;
  for (int c = 0; c < static_cast<int>(t.columns.size()); ++c)
    if (c > 0 && t.numeric[c] && t.columns[c].size() > 5 && t.columns[c].ends_with("_mean")) means.push_back(c);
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
    throw UserError(t.file + ": no design history to plot (expected columns iteration, score, <link>_deg..., tr_side_deg)");
  return out;
}

}  // namespace squama::scene
