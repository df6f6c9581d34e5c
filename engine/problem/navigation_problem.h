// A point-navigation project ready for training or evaluation: the project
// (with its design applied), its compiled SimModel, and a factory for
// environments.
//
// Each environment compiles its own SimModel: stepping Simulators that share
// one SimModel from two threads fails in Simbody 3.7 ("State Cache entry was
// out of date ... Stage Instance"), so sharing across threads is unsafe until
// engine/sim fixes it. Within a thread the model is shared as designed.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/learn/evaluate.h"
#include "engine/learn/policy_json.h"
#include "engine/scale/scale_library.h"
#include "engine/task/delivery.h"
#include "engine/task/ski.h"
#include "engine/task/point_navigation.h"

namespace squama {

struct NavigationProblem {
  Project project;
  std::unique_ptr<SimModel> model;
  ScaleLibrary scales;

  std::unique_ptr<Environment> make_env() const;
  // An environment of the same robot with another design (radians per link).
  std::unique_ptr<Environment> make_env(const std::vector<double>& orientation) const;
  ActionScaling action_scaling() const;       // to the joint limits
  nlohmann::json observation_layout() const;  // task/observation_layout.h
};

// Reads the project (and the design file when non-empty). Throws UserError
// naming the project file when its [task] takes no policy (point_navigation
// or delivery). make_env() gives a PointNavigation or a Delivery. `engine`:
// model/engine_choice.h (automatic keeps the project's).
NavigationProblem load_navigation_problem(const std::string& project_file,
                                          const std::string& design_file,
                                          const ScaleLibrary& scales,
                                          SimEngine engine = SimEngine::automatic);

// The same from a project in memory (its design as given): for callers that
// edit a loaded project. Throws UserError as above.
NavigationProblem navigation_problem(Project project, const ScaleLibrary& scales);

// The deterministic action rule of `policy` on `project`'s point-navigation
// task. Throws UserError naming `file` when the policy's observation or
// action count does not fit the project (another robot's policy).
ActionRule navigation_policy_rule(const Policy& policy, const Project& project, const std::string& file);

// trajectory.csv of an evaluation: one row per control step (step -1: after reset)
//   episode, step, t, head_x, head_y, head_theta, target_x, target_y, targets_reached,
//   <joint>_rad...
// and for delivery, after head_theta:
//   object_x, object_y, object_theta, zone_x, zone_y, delivered
struct NavTrajectory {
  std::string csv;
  void record(int episode, int step, const Environment& env);  // PointNavigation or Delivery
};
NavTrajectory nav_trajectory_header(const Project& project);

}  // namespace squama
