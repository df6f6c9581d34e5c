// Skiing (paper Sec. 8.1, Fig. 1) on the Simbody robot in contact mode: the
// robot starts at rest at the project's initial pose on the [terrain] and
// must reach task.ski's target (placed in the frame of the head link's
// initial pose) and stop within stop_radius of it. The head link is the
// robot's body; the others (the ski boards) carry it. Reward and its
// weights: SkiSettings (engine/model/project.h).
//
// Observation (observation_layout.h):
//   cos d_i, sin d_i (links) | q_j [rad] | qdot_j [rad/s] |
//   target in the head frame [m] (2) | head velocity in the head frame [m/s] (2) |
//   terrain normal under the head in the head's frame: x, y (2; 0 when
//   upright on level ground, the tilt's sine)
// Action: as point navigation's (joint references over the limits, held one
// control period).
// An episode ends when the robot stops at the target (success), falls (the
// head's tilt from the terrain normal beyond fall_tilt, or the head touching
// the terrain), diverges, or after episode_seconds.
// Metrics: success_rate (stopped at the target), fall_rate,
// final_distance_m (head to target at the end), final_speed_m_s,
// time_s (to the stop; a failed episode counts at its length),
// overshoot_m (farthest past the target line), top_speed_m_s. Speeds are
// the head's horizontal speed.
#pragma once

#include <memory>
#include <vector>

#include "engine/task/environment.h"
#include "engine/task/robot_task.h"

namespace squama {

class Ski final : public RobotTask<Environment> {
 public:
  Ski(const SimModel& model, const std::vector<double>& orientation,
      std::shared_ptr<const SimModel> owned = nullptr);

  int observation_size() const override { return 2 * links_ + 2 * joints_ + 6; }
  void reset(Rng& rng) override;
  void observe(double* obs) const override;
  StepResult finish_step(Rng& rng) override;
  EpisodeMetrics metrics() const override;
  TaskSummary summarize(const std::vector<EpisodeMetrics>& episodes,
                        const std::vector<double>& returns) const override;

  Vec2 target() const { return target_; }
  bool stopped() const { return stopped_; }
  bool fallen() const { return fallen_; }
  // The head's tilt [rad] from the terrain normal under it, now.
  double tilt() const;
  // Whether any contact point of the head presses on the terrain now.
  bool head_touches() const;

 private:
  void diverged() override { diverged_ = true; }
  double overshoot(Vec2 head) const;  // m past the target line (0 before it)
  Vec2 head_velocity() const;

  Vec2 target_, start_, along_;  // along_: unit start -> target
  double distance_ = 0.0, overshoot_ = 0.0, max_overshoot_ = 0.0, top_speed_ = 0.0, speed_ = 0.0;
  bool stopped_ = false, fallen_ = false, diverged_ = false;
  double stopped_at_ = 0.0;
  mutable std::vector<LinkPose3> transforms_;
  mutable std::vector<Vec2> linear_;
  mutable std::vector<double> angular_;
  mutable std::vector<ContactForce3> forces_;
};

}  // namespace squama
