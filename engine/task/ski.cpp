#include "engine/task/ski.h"

#include <algorithm>
#include <cmath>

#include "engine/model/terrain.h"

namespace squama {

namespace {
// Sums of an episode's metrics.
enum Sum { kStopped, kFallen, kFinalDistance, kFinalSpeed, kTime, kOvershoot, kTopSpeed, kSums };

// The terrain's upward unit normal under (x, y).
std::array<double, 3> normal_at(const Terrain& t, double x, double y) {
  double n[3];
  terrain_normal(sample_terrain(t, x, y), n);
  return {n[0], n[1], n[2]};
}
}  // namespace

Ski::Ski(const SimModel& model, const std::vector<double>& orientation, std::shared_ptr<const SimModel> owned)
    : RobotTask(model, orientation, std::move(owned)) {}

void Ski::reset(Rng& /*rng*/) {
  reset_robot();
  sim_.link_poses(poses_);
  const LinkPose start = poses_[0];
  start_ = start.origin();
  target_ = start.to_world(sim_.model().project().task.ski.target);
  along_ = (1.0 / norm(target_ - start_)) * (target_ - start_);
  distance_ = norm(target_ - start_);
  overshoot_ = max_overshoot_ = top_speed_ = speed_ = 0.0;
  stopped_ = fallen_ = diverged_ = false;
  stopped_at_ = 0.0;
}

double Ski::overshoot(Vec2 h) const { return std::max(0.0, dot(h - target_, along_)); }

Vec2 Ski::head_velocity() const {
  sim_.link_velocities(linear_, angular_);
  return linear_[0];
}

double Ski::tilt() const {
  sim_.link_transforms(transforms_);
  const LinkPose3& h = transforms_[0];
  const std::array<double, 3> n = normal_at(sim_.model().project().terrain, h.p[0], h.p[1]);
  const double c = h.R[2] * n[0] + h.R[5] * n[1] + h.R[8] * n[2];  // head z axis . normal
  return std::acos(std::clamp(c, -1.0, 1.0));
}

bool Ski::head_touches() const {
  sim_.contact_forces_3d(forces_);
  const std::vector<ContactPoint>& contacts = sim_.model().contacts();
  for (size_t k = 0; k < contacts.size() && k < forces_.size(); ++k)
    if (contacts[k].link == 0 && (forces_[k].force[0] != 0.0 || forces_[k].force[1] != 0.0 || forces_[k].force[2] != 0.0))
      return true;
  return false;
}

void Ski::observe(double* obs) const {
  int k = observe_robot(obs);
  sim_.link_poses(poses_);
  const LinkPose& h = poses_[0];
  const Vec2 d = rotate(target_ - h.origin(), -h.theta);
  const Vec2 v = rotate(head_velocity(), -h.theta);
  obs[k++] = d.x;
  obs[k++] = d.y;
  obs[k++] = v.x;
  obs[k++] = v.y;
  sim_.link_transforms(transforms_);
  const LinkPose3& t = transforms_[0];
  const std::array<double, 3> n = normal_at(sim_.model().project().terrain, t.p[0], t.p[1]);
  // R^T n: the normal in the head's frame (its x and y components).
  obs[k++] = t.R[0] * n[0] + t.R[3] * n[1] + t.R[6] * n[2];
  obs[k++] = t.R[1] * n[0] + t.R[4] * n[1] + t.R[7] * n[2];
}

StepResult Ski::finish_step(Rng& /*rng*/) {
  const SkiSettings& k = sim_.model().project().task.ski;
  StepResult r;
  end_control_step();
  const Vec2 h = head();
  const double d = norm(target_ - h), o = overshoot(h);
  speed_ = norm(head_velocity());
  top_speed_ = std::max(top_speed_, speed_);
  r.reward = (k.progress_weight * (distance_ - d) - k.overshoot_weight * (o - overshoot_)) / body_length_;
  if (d < k.brake_radius) r.reward -= k.speed_weight * speed_ / body_length_ * dt_;
  distance_ = d;
  overshoot_ = o;
  max_overshoot_ = std::max(max_overshoot_, o);
  if (tilt() > k.fall_tilt || head_touches()) {
    fallen_ = true;
    r.reward -= k.fall_penalty;
    r.terminated = true;
    return r;
  }
  if (d < k.stop_radius && speed_ < k.stop_speed) {
    stopped_ = true;
    stopped_at_ = sim_.time();
    r.reward += k.stop_bonus;
    r.terminated = true;
    return r;
  }
  r.truncated = out_of_time();
  return r;
}

EpisodeMetrics Ski::metrics() const {
  EpisodeMetrics m;
  m.sums.assign(kSums, 0.0);
  m.sums[kStopped] = stopped_ ? 1.0 : 0.0;
  m.sums[kFallen] = fallen_ ? 1.0 : 0.0;
  m.sums[kFinalDistance] = distance_;
  m.sums[kFinalSpeed] = speed_;
  m.sums[kTime] = stopped_ ? stopped_at_ : sim_.model().project().task.episode_seconds;
  m.sums[kOvershoot] = max_overshoot_;
  m.sums[kTopSpeed] = top_speed_;
  m.seconds = sim_.time();
  m.diverged = diverged_;
  return m;
}

TaskSummary Ski::summarize(const std::vector<EpisodeMetrics>& episodes, const std::vector<double>& returns) const {
  TaskSummary s = summary_base(episodes, returns);
  const std::vector<double> mean = mean_sums(episodes, kSums);
  s.metrics = {{"success_rate", mean[kStopped]},       {"fall_rate", mean[kFallen]},
               {"final_distance_m", mean[kFinalDistance]}, {"final_speed_m_s", mean[kFinalSpeed]},
               {"time_s", mean[kTime]},                {"overshoot_m", mean[kOvershoot]},
               {"top_speed_m_s", mean[kTopSpeed]}};
  return s;
}

}  // namespace squama
