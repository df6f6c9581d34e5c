// A cheap, Simbody-free stand-in for point navigation: a 2-D point mass
// (unit mass, linear drag 0.5/s) pushed by a force a in [-1, 1]^2 N, 0.1 s
// control steps with 10 substeps, goals 1 m away in a random direction
// (arrival radius 0.1 m), 10 s episodes. Same reward shape as
// PointNavigation (progress per unit distance plus a bonus of 1 per arrival).
// Observation: goal - position (2), velocity (2).
// It tests that PPO learns, in seconds instead of hours. `force_gain` scales
// the force (a stand-in for how well a design converts actuation into motion,
// for the co-design tests).
#pragma once

#include <functional>
#include <vector>

#include "engine/task/navigation_environment.h"
#include "engine/util/vec2.h"

namespace squama {

class PointMassNavigation final : public NavigationEnvironment {
 public:
  explicit PointMassNavigation(double force_gain = 1.0) : gain_(force_gain) {}
  // A stand-in with a design: the force gain is gain_of_design(design), and
  // set_design() changes it for later episodes.
  using GainOfDesign = std::function<double(const std::vector<double>&)>;
  PointMassNavigation(GainOfDesign gain_of_design, const std::vector<double>& design)
      : gain_(gain_of_design(design)), gain_of_design_(std::move(gain_of_design)) {}
  bool set_design(const std::vector<double>& design) override {
    if (!gain_of_design_) return false;
    gain_ = gain_of_design_(design);
    return true;
  }
  int observation_size() const override { return 4; }
  int action_size() const override { return 2; }
  double control_period() const override { return 0.1; }
  double body_length() const override { return 1.0; }
  void reset(Rng& rng) override;
  void observe(double* obs) const override;
  StepResult step(const double* action, Rng& rng) override;

 private:
  void new_goal(Rng& rng);
  double gain_ = 1.0;
  GainOfDesign gain_of_design_;
  Vec2 pos_, vel_, goal_;
  double t_ = 0, goal_start_ = 0, distance_ = 0;
  int steps_ = 0;
};

}  // namespace squama
