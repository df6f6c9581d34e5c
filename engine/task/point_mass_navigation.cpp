#include "engine/task/point_mass_navigation.h"

#include <algorithm>
#include <cmath>

namespace squama {

namespace {
constexpr double kGoalDistance = 1.0, kArrival = 0.1, kDrag = 0.5;
constexpr int kSubsteps = 10, kMaxSteps = 100;
}  // namespace

void PointMassNavigation::new_goal(Rng& rng) {
  const double phi = 2.0 * M_PI * rng.uniform();
  goal_ = pos_ + kGoalDistance * Vec2{std::cos(phi), std::sin(phi)};
  goal_start_ = t_;
  distance_ = kGoalDistance;
}

void PointMassNavigation::reset(Rng& rng) {
  pos_ = {};
  vel_ = {};
  t_ = 0;
  steps_ = 0;
  metrics_ = NavMetrics{};
  new_goal(rng);
}

void PointMassNavigation::observe(double* obs) const {
  obs[0] = goal_.x - pos_.x;
  obs[1] = goal_.y - pos_.y;
  obs[2] = vel_.x;
  obs[3] = vel_.y;
}

StepResult PointMassNavigation::step(const double* action, Rng& rng) {
  const Vec2 force = gain_ * Vec2{std::clamp(action[0], -1.0, 1.0), std::clamp(action[1], -1.0, 1.0)};
  const double h = control_period() / kSubsteps;
  for (int i = 0; i < kSubsteps; ++i) {  // semi-implicit Euler
    vel_ = vel_ + h * (force - kDrag * vel_);
    pos_ = pos_ + h * vel_;
  }
  t_ += control_period();
  ++steps_;
  StepResult r;
  const double now = norm(goal_ - pos_);
  r.reward = (distance_ - now) / kGoalDistance;
  distance_ = now;
  if (now < kArrival) {
    r.reward += 1.0;
    metrics_.targets_reached += 1;
    metrics_.completed_distance += kGoalDistance;
    metrics_.completed_time += t_ - goal_start_;
    new_goal(rng);
  }
  metrics_.seconds = t_;
  r.truncated = steps_ >= kMaxSteps;
  return r;
}

}  // namespace squama
