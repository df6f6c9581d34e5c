// The workbench's Simulation tab: the project simulated live
// (engine/problem/live_run.h: its open-loop gait, or point navigation driven by
// a loaded policy) with play/pause/step/reset, speed and a scrub slider over
// the recorded history, seen from above or in 3D (the default in contact
// mode). The model is rebuilt whenever the edited project or the policy
// changes and validates; until then the rest pose is shown.
#pragma once

#include <memory>
#include <string>

#include "app/gui/orbit_canvas.h"
#include "app/gui/scene_canvas.h"
#include "engine/model/project.h"
#include "engine/scale/scale_library.h"
#include "engine/sim/sim_model.h"
#include "engine/problem/live_run.h"

namespace squama::gui {

struct LiveSimulation {
  Project built_from;  // the project `model` was compiled from
  std::string built_policy;
  std::unique_ptr<SimModel> model;
  std::unique_ptr<LiveRun> run;
  std::string build_error;
  float speed = 1.0f;
  CanvasState canvas;
  // Point navigation: the policy file that drives the robot ("" = zero actions).
  std::string policy_file;
  std::string policy_input;  // the text field
  // 0: the project's mode decides (3D for contact mode), 1: top view, 2: 3D.
  int view = 0;
  OrbitState orbit;
  // A policy task starts as episode `episode` of `squama eval --seed seed`.
  int seed = 1, episode = 0;
  int built_seed = 1, built_episode = 0;
};

// Makes `sim` simulate `project` with sim.policy_file from episode
// (sim.seed, sim.episode) (a no-op when it already does). A policy that cannot be read or does not
// fit the robot leaves sim.build_error set and no run.
void sync_live_simulation(LiveSimulation& sim, const Project& project, const ScaleLibrary& scales);
// Whether the panel shows the 3D view for `project`.
bool shows_3d(const LiveSimulation& sim, const Project& project);

// `valid`: the project passed validation (otherwise the rest pose is drawn).
void simulation_panel(LiveSimulation& sim, const Project& project, const ScaleLibrary& scales, bool valid);

}  // namespace squama::gui
