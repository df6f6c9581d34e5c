// Pictures of a run's CSV outputs (engine/io/run_folder.h): its learning
// curves, and its design history as stacked charts over iterations — the
// orientation columns, the score and the trust-region side length, each
// chart present only when its columns are.
#pragma once

#include <string>

#include "engine/io/csv_table.h"
#include "engine/scene/scene.h"

namespace squama::scene {

// Every numeric column against the first, one chart each (small multiples,
// each on its own y axis: a run's columns have unrelated scales), in a grid
// two charts wide when there are more than two; chart i in series colour i.
// UserError when there is no numeric column. A method comparison's
// best_so_far.csv (columns <method>_mean, _min, _max) is one chart instead:
// each method's mean best-so-far score over evaluations. A batch's curves.csv
// (squama batch: project, method, round, control_steps, <metric>_mean,
// <metric>_std, seeds) is one chart per project, each method's mean over a
// band of +- one std across seeds.
Scene run_curves_scene(const CsvTable& curves, const std::string& title = "");
// Where chart `index` of `count` sits in run_curves_scene (chart units).
Vec2 run_curves_offset(int index, int count);

// x = the `iteration` column (else the first). UserError when no chart has data.
Scene design_history_scene(const CsvTable& history, const std::string& title = "");

// Vertical and horizontal distance between stacked charts, chart units.
inline constexpr double kChartStride = 1.45;
inline constexpr double kChartColumnStride = 2.1;

}  // namespace squama::scene
