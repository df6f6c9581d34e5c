// The workbench's Run tab: a run monitor. It opens a run folder
// (engine/io/run_folder.h), plots its learning curves and design history,
// shows summary.json / eval.json, and re-reads files whose mtime or size
// changed (polled twice a second) while the run is going.
#pragma once

#include <memory>
#include <string>

#include "app/gui/scene_canvas.h"
#include "engine/io/run_folder.h"

namespace squama::gui {

struct RunMonitor {
  std::string dir_input;
  std::unique_ptr<RunFolder> folder;
  double last_poll = -1e9;  // ImGui time of the last refresh, s
  int reloads = 0;          // refreshes that found a change
  CanvasState curves_canvas, history_canvas;
};

// Opens `dir` (replacing the current folder) and reads what it holds.
void open_run(RunMonitor& monitor, const std::string& dir);
// Re-reads changed files when `now` is at least `period` s after the last poll.
void poll_run(RunMonitor& monitor, double now, double period = 0.5);

void run_panel(RunMonitor& monitor);

}  // namespace squama::gui
