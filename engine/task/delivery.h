// Object delivery (paper Sec. 8.1, Fig. 8) on the Simbody robot in planar
// mode: task.delivery's [[world.object]] starts at a seeded random place in
// front of the head (distance, angle and spin drawn uniformly; redrawn until
// it touches nothing) and must be pushed until its frame origin lies within
// zone_radius of the zone. Places are in the frame of the head's initial
// pose. The episode ends on delivery or after episode_seconds.
//
// Observation (observation_layout.h):
//   cos d_i, sin d_i (links) | q_j [rad] | qdot_j [rad/s] |
//   object in the head frame [m] (2) | object heading in the head frame: cos, sin (2) |
//   zone in the head frame [m] (2)
// Action: as point navigation's (joint references over the limits, held one
// control period).
// Reward per step, distances over the body length L:
//   approach_weight (d_head,object before - after) / L
//   + delivery_weight (d_object,zone before - after) / L
//   + completion_bonus on delivery.
// Metrics: success_rate, time_to_deliver_s (an undelivered episode counts at
// its full length), final_distance_m (object to zone at the end),
// delivered, start_distance_m.
#pragma once

#include <memory>
#include <vector>

#include "engine/contact/collision_world.h"
#include "engine/task/environment.h"
#include "engine/task/robot_task.h"

namespace squama {

class Delivery final : public RobotTask<Environment> {
 public:
  Delivery(const SimModel& model, const std::vector<double>& orientation,
           std::shared_ptr<const SimModel> owned = nullptr);

  int observation_size() const override { return 2 * links_ + 2 * joints_ + 6; }
  void reset(Rng& rng) override;
  void observe(double* obs) const override;
  StepResult finish_step(Rng& rng) override;
  EpisodeMetrics metrics() const override;
  TaskSummary summarize(const std::vector<EpisodeMetrics>& episodes,
                        const std::vector<double>& returns) const override;

  Vec2 zone() const { return zone_; }
  Vec2 object_position() const;
  bool delivered() const { return delivered_; }

 private:
  bool object_clear() const;  // the object touches no link or wall at the current state
  void diverged() override { diverged_ = true; }

  CollisionWorld world_;
  int object_ = 0;
  Vec2 zone_;
  double to_object_ = 0.0, to_zone_ = 0.0, start_distance_ = 0.0;
  bool delivered_ = false, diverged_ = false;
  double delivered_at_ = 0.0;
  mutable std::vector<LinkPose> objects_;
};

}  // namespace squama
