// The workbench's Run tab: a run monitor. It opens a run folder
// (engine/io/run_folder.h), plots its learning curves and design history,
// shows summary.json / eval.json, and re-reads files whose mtime or size
// changed (polled twice a second) while the run is going. On a batch folder
// (squama batch) it lists every run with its state and metric (re-read every
// 2 s) and opens any of them.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "app/gui/scene_canvas.h"
#include "engine/io/run_folder.h"
#include "engine/study/batch_status.h"

namespace squama::gui {

struct RunMonitor {
  std::string dir_input;
  std::unique_ptr<RunFolder> folder;
  double last_poll = -1e9;  // ImGui time of the last refresh, s
  int reloads = 0;          // refreshes that found a change
  CanvasState curves_canvas, history_canvas;
  std::optional<BatchStatus> batch;  // the folder's runs, when it holds a batch (sweep.toml)
  std::string batch_error;           // why its sweep.toml did not read
  double last_batch_poll = -1e9;
  std::string parent_batch;  // the batch folder this run was opened from ("" = none)
};

// Opens `dir` (replacing the current folder) and reads what it holds.
void open_run(RunMonitor& monitor, const std::string& dir);
// Opens run `index` of the monitored batch, remembering the batch to go back to.
void open_batch_run(RunMonitor& monitor, size_t index);
// Re-reads changed files when `now` is at least `period` s after the last poll.
// A batch's run list is re-read every `batch_period` s.
void poll_run(RunMonitor& monitor, double now, double period = 0.5, double batch_period = 2.0);

void run_panel(RunMonitor& monitor);

}  // namespace squama::gui
