// The workbench's Simulation tab: the project's open-loop gait simulated
// live (engine/task/live_run.h) with play/pause/step/reset, speed and a
// scrub slider over the recorded history. The model is rebuilt whenever the
// edited project changes and validates; until then the rest pose is shown.
#pragma once

#include <memory>
#include <string>

#include "app/gui/scene_canvas.h"
#include "engine/model/project.h"
#include "engine/scale/scale_library.h"
#include "engine/sim/sim_model.h"
#include "engine/task/live_run.h"

namespace squama::gui {

struct LiveSimulation {
  Project built_from;  // the project `model` was compiled from
  std::unique_ptr<SimModel> model;
  std::unique_ptr<LiveRun> run;
  std::string build_error;
  float speed = 1.0f;
  CanvasState canvas;
};

// Makes `sim` simulate `project` (a no-op when it already does).
void sync_live_simulation(LiveSimulation& sim, const Project& project, const ScaleLibrary& scales);

// `valid`: the project passed validation (otherwise the rest pose is drawn).
void simulation_panel(LiveSimulation& sim, const Project& project, const ScaleLibrary& scales, bool valid);

}  // namespace squama::gui
