// Point navigation (paper Sec. 7) on the Simbody robot. A target is placed
// target_distance (0: one body length) from the head link's centre in a
// uniformly random direction, and again from wherever the head is when it
// arrives (within arrival_radius). The episode lasts episode_seconds.
// With task.targets = "line" (point tracking, paper Sec. 8.2) target k sits
// at (k + 1) target_distance from the head's start along the initial
// heading turned by task.line_angle; the k-th arrival moves it to k + 1.
//
// Observation (observation_layout.h, run.py's order):
//   cos d_i, sin d_i (links) | q_j [rad] | qdot_j [rad/s] | target in the head frame [m] (2)
// qdot is the finite difference over the last control period (0 after
// reset), exactly as the deployment runner computes it from servo readings.
// Action a_j in [-1, 1]: joint reference q_ref = centre_j + half_range_j a_j,
// the joint limits' midpoint and half range, held for one control period.
// Reward per step: progress toward the target in body lengths,
//   (dist_before - dist_after) / body_length, plus arrival_bonus per arrival
// (the default 1 equals the progress of one whole target at one body length).
#pragma once

#include <memory>
#include <vector>

#include "engine/task/navigation_environment.h"
#include "engine/task/robot_task.h"

namespace squama {

class PointNavigation final : public RobotTask<NavigationEnvironment> {
 public:
  // `orientation`: the design [rad], one per link. `owned` (optional) keeps
  // the model alive with the environment (see NavigationProblem::make_env).
  PointNavigation(const SimModel& model, const std::vector<double>& orientation,
                  std::shared_ptr<const SimModel> owned = nullptr);

  int observation_size() const override { return 2 * links_ + 2 * joints_ + 2; }
  void reset(Rng& rng) override;
  void observe(double* obs) const override;
  StepResult finish_step(Rng& rng) override;

  // Follows `waypoints` (world, m) in order from the next reset instead of
  // drawing random targets: each arrival moves the target to the next one;
  // after the last, route_done() holds and the target stays. Empty: random
  // targets again. The observation, reward and metrics are unchanged.
  void set_route(std::vector<Vec2> waypoints);
  bool route_done() const { return !route_.empty() && next_waypoint_ > route_.size(); }
  // Waypoints reached so far on the route.
  int waypoints_reached() const { return metrics_.targets_reached; }

  Vec2 target() const { return target_; }
  // Joint references [rad] for an action (clipped to [-1, 1]).
  void action_to_targets(const double* action, std::vector<double>& targets) const;

 private:
  void new_target(Rng& rng);
  void diverged() override { metrics_.diverged = true; }

  double target_distance_ = 0.3, arrival_radius_ = 0.05, bonus_ = 1.0;
  Vec2 target_;
  double target_start_ = 0.0, distance_ = 0.0, leg_distance_ = 0.0;
  bool line_ = false;  // task.targets = "line"
  Vec2 line_start_, line_direction_;
  std::vector<Vec2> route_;
  size_t next_waypoint_ = 0;  // route_[next_waypoint_ - 1] is the target
};

}  // namespace squama
