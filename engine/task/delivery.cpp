#include "engine/task/delivery.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/util/check.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {
// Sums of an episode's metrics.
enum Sum { kDelivered, kTime, kFinalDistance, kStartDistance, kSums };
}  // namespace

Delivery::Delivery(const SimModel& model, const std::vector<double>& orientation,
                   std::shared_ptr<const SimModel> owned)
    : RobotTask(model, orientation, std::move(owned)),
      world_(build_collision_world(model.project())) {
  object_ = model.project().task.delivery.object;
  SQUAMA_ASSERT(object_ >= 0 && object_ < model.object_count(), "the delivered object exists");
}

Vec2 Delivery::object_position() const {
  sim_.object_poses(objects_);
  return objects_[static_cast<size_t>(object_)].origin();
}

bool Delivery::object_clear() const {
  const SimModel& m = sim_.model();
  sim_.link_poses(poses_);
  sim_.object_poses(objects_);
  std::vector<Pose2> pose;
  for (const LinkPose& l : poses_) pose.push_back(pose2(l.origin(), l.theta));
  for (int k = 0; k < m.object_count(); ++k) {
    const LinkPose& o = objects_[static_cast<size_t>(k)];
    pose.push_back(pose2(o.origin() + rotate(m.object_mass_properties(k).com, o.theta), o.theta));
  }
  std::vector<BodyContact> found;
  find_contacts(world_, pose, std::vector<double>(pose.size(), 0.002), found);
  const int body = links_ + object_;
  for (const BodyContact& c : found)
    if ((c.a == body || c.b == body) && c.separation < 0.002) return false;
  return true;
}

void Delivery::reset(Rng& rng) {
  const Project& p = sim_.model().project();
  const DeliverySettings& d = p.task.delivery;
  const WorldObject& o = p.world.objects[static_cast<size_t>(object_)];
  reset_robot();  // placing the object moves no joint
  sim_.link_poses(poses_);
  const LinkPose start = poses_[0];
  zone_ = start.to_world(d.zone);
  // Draw until the object touches nothing (every draw from rng: a pure
  // function of the seed).
  for (int attempt = 0;; ++attempt) {
    const double r =
        d.object_distance_min + (d.object_distance_max - d.object_distance_min) * rng.uniform();
    const double a = d.object_angle * (2.0 * rng.uniform() - 1.0);
    const double spin = d.object_spin * (2.0 * rng.uniform() - 1.0);
    sim_.place_object(object_, start.to_world(r * Vec2{std::cos(a), std::sin(a)}),
                      start.theta + o.heading + spin);
    if (object_clear()) break;
    if (attempt == 100)
      throw UserError(fmt::format(
          "{}: task.object_distance: 100 start places of object '{}' all touch the robot or a "
          "wall; move the range further out",
          p.source_file, o.name));
  }
  delivered_ = diverged_ = false;
  delivered_at_ = 0.0;
  const Vec2 obj = object_position();
  to_object_ = norm(obj - head());
  to_zone_ = start_distance_ = norm(obj - zone_);
}

void Delivery::observe(double* obs) const {
  int k = observe_robot(obs);
  sim_.link_poses(poses_);
  sim_.object_poses(objects_);
  const LinkPose& h = poses_[0];
  const LinkPose& o = objects_[static_cast<size_t>(object_)];
  const Vec2 obj = rotate(o.origin() - h.origin(), -h.theta);
  const Vec2 zone = rotate(zone_ - h.origin(), -h.theta);
  obs[k++] = obj.x;
  obs[k++] = obj.y;
  obs[k++] = std::cos(o.theta - h.theta);
  obs[k++] = std::sin(o.theta - h.theta);
  obs[k++] = zone.x;
  obs[k++] = zone.y;
}

StepResult Delivery::finish_step(Rng& /*rng*/) {
  const DeliverySettings& d = sim_.model().project().task.delivery;
  StepResult r;
  end_control_step();
  const Vec2 obj = object_position();
  const double to_object = norm(obj - head()), to_zone = norm(obj - zone_);
  r.reward =
      (d.approach_weight * (to_object_ - to_object) + d.delivery_weight * (to_zone_ - to_zone)) /
      body_length_;
  to_object_ = to_object;
  to_zone_ = to_zone;
  if (to_zone < d.zone_radius) {
    r.reward += d.completion_bonus;
    delivered_ = true;
    delivered_at_ = sim_.time();
    r.terminated = true;
    return r;
  }
  r.truncated = out_of_time();
  return r;
}

EpisodeMetrics Delivery::metrics() const {
  EpisodeMetrics m;
  m.sums.assign(kSums, 0.0);
  m.sums[kDelivered] = delivered_ ? 1.0 : 0.0;
  m.sums[kTime] = delivered_ ? delivered_at_ : sim_.model().project().task.episode_seconds;
  m.sums[kFinalDistance] = to_zone_;
  m.sums[kStartDistance] = start_distance_;
  m.seconds = sim_.time();
  m.diverged = diverged_;
  return m;
}

TaskSummary Delivery::summarize(const std::vector<EpisodeMetrics>& episodes,
                                const std::vector<double>& returns) const {
  TaskSummary s = summary_base(episodes, returns);
  const std::vector<double> mean = mean_sums(episodes, kSums);
  s.metrics = {{"success_rate", mean[kDelivered]},
               {"time_to_deliver_s", mean[kTime]},
               {"final_distance_m", mean[kFinalDistance]},
               {"delivered", mean[kDelivered] * static_cast<double>(episodes.size())},
               {"start_distance_m", mean[kStartDistance]}};
  return s;
}

}  // namespace squama
