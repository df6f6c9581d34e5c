#include "engine/task/point_navigation.h"

#include <algorithm>
#include <cmath>

#include "engine/util/check.h"

namespace squama {

PointNavigation::PointNavigation(const SimModel& model, const std::vector<double>& orientation,
                                 std::shared_ptr<const SimModel> owned)
    : RobotTask(model, orientation, std::move(owned)) {
  const Project& p = model.project();
  target_distance_ = p.task.target_distance > 0 ? p.task.target_distance : body_length_;
  arrival_radius_ = p.task.arrival_radius;
  bonus_ = p.task.arrival_bonus;
  line_ = p.task.targets == TargetPattern::line;
}

void PointNavigation::new_target(Rng& rng) {
  target_start_ = sim_.time();
  if (!route_.empty()) {
    if (next_waypoint_++ < route_.size()) target_ = route_[next_waypoint_ - 1];
    distance_ = leg_distance_ = norm(target_ - head());
    return;
  }
  if (line_) {
    const double along = (metrics_.targets_reached + 1) * target_distance_;
    target_ = line_start_ + along * line_direction_;
    distance_ = leg_distance_ = norm(target_ - head());
    return;
  }
  const double phi = 2.0 * M_PI * rng.uniform();
  target_ = head() + target_distance_ * Vec2{std::cos(phi), std::sin(phi)};
  distance_ = leg_distance_ = target_distance_;
}

void PointNavigation::set_route(std::vector<Vec2> waypoints) {
  route_ = std::move(waypoints);
  next_waypoint_ = 0;
}

void PointNavigation::reset(Rng& rng) {
  reset_robot();
  metrics_ = NavMetrics{};
  next_waypoint_ = 0;
  if (line_) {
    sim_.link_poses(poses_);
    line_start_ = poses_[0].origin();
    const double a = poses_[0].theta + sim_.model().project().task.line_angle;
    line_direction_ = {std::cos(a), std::sin(a)};
  }
  new_target(rng);
}

void PointNavigation::observe(double* obs) const {
  int k = observe_robot(obs);
  sim_.link_poses(poses_);
  const double c = std::cos(poses_[0].theta), s = std::sin(poses_[0].theta);
  const Vec2 d = target_ - poses_[0].origin();
  obs[k++] = c * d.x + s * d.y;
  obs[k++] = -s * d.x + c * d.y;
}

void PointNavigation::action_to_targets(const double* action, std::vector<double>& targets) const {
  joint_references(sim_.model().project(), action, targets);
}

StepResult PointNavigation::finish_step(Rng& rng) {
  StepResult r;
  end_control_step();
  const double now = norm(target_ - head());
  r.reward = (distance_ - now) / body_length_;
  distance_ = now;
  if (now < arrival_radius_ && !route_done()) {
    r.reward += bonus_;
    metrics_.targets_reached += 1;
    metrics_.completed_distance += leg_distance_;
    metrics_.completed_time += sim_.time() - target_start_;
    new_target(rng);
  }
  metrics_.seconds = sim_.time();
  r.truncated = out_of_time();
  return r;
}

}  // namespace squama
