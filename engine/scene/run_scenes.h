// Pictures of a run's CSV outputs (engine/io/run_folder.h): its learning
// curves, and its design history as stacked charts over iterations — the
// orientation columns, the score and the trust-region side length, each
// chart present only when its columns are.
#pragma once

#include <string>

#include "engine/io/csv_table.h"
#include "engine/scene/scene.h"

namespace squama::scene {

// Every numeric column against the first. UserError when there is none.
Scene run_curves_scene(const CsvTable& curves, const std::string& title = "");

// x = the `iteration` column (else the first). UserError when no chart has data.
Scene design_history_scene(const CsvTable& history, const std::string& title = "");

// Vertical distance between stacked charts, chart units.
inline constexpr double kChartStride = 1.45;

}  // namespace squama::scene
