// What every policy task on the Simbody robot shares (PointNavigation,
// Delivery): the simulator and design, the control period and time limit,
// the robot's observation blocks and the action-to-reference map
// (robot_io.h), and the joint angles kept for the joint-rate observation.
// `Base` is the task family's interface (Environment, NavigationEnvironment).
//
// step() runs in three phases, for a viewer that draws every physics step
// (LiveRun): begin_step(action), advance() steps_per_control() times (it
// throws SimulationDiverged), then finish_step(rng); step() is exactly this,
// with a diverged simulation ending the episode (terminated, no reward).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "engine/sim/simulator.h"
#include "engine/task/environment.h"
#include "engine/task/robot_io.h"
#include "engine/util/check.h"
#include "engine/util/vec2.h"

namespace squama {

// The phases of a robot task's control step, whatever the task.
class PhasedTask {
 public:
  virtual ~PhasedTask() = default;
  virtual void begin_step(const double* action) = 0;
  virtual void advance() = 0;
  virtual StepResult finish_step(Rng& rng) = 0;
  virtual int steps_per_control() const = 0;
  virtual const Simulator& simulator() const = 0;
};

template <class Base>
class RobotTask : public Base, public PhasedTask {
 public:
  int action_size() const override { return joints_; }
  int design_inputs() const override { return 2 * links_; }
  double control_period() const override { return dt_; }
  double body_length() const override { return body_length_; }
  bool set_design(const std::vector<double>& orientation) override {
    SQUAMA_ASSERT(orientation.size() == orientation_.size(), "one orientation per link");
    orientation_ = orientation;
    return true;
  }

  const Simulator& simulator() const override { return sim_; }
  int steps_per_control() const override { return sim_.model().steps_per_control(); }
  void begin_step(const double* action) override { apply_action(action); }
  void advance() override { sim_.step(); }
  StepResult step(const double* action, Rng& rng) override {
    begin_step(action);
    try {
      sim_.run(steps_per_control());
    } catch (const SimulationDiverged&) {
      diverged();
      StepResult r;
      r.terminated = true;
      return r;
    }
    return finish_step(rng);
  }
  // The head link's centre [m, world].
  Vec2 head() const {
    sim_.link_poses(poses_);
    return poses_[0].origin();
  }

 protected:
  // `orientation`: the design [rad], one per link. `owned` (optional) keeps
  // the model alive with the task (see NavigationProblem::make_env).
  RobotTask(const SimModel& model, const std::vector<double>& orientation,
            std::shared_ptr<const SimModel> owned)
      : owned_(std::move(owned)), sim_(model), orientation_(orientation) {
    const Project& p = model.project();
    links_ = model.link_count();
    joints_ = model.joint_count();
    dt_ = model.steps_per_control() * p.sim.time_step;
    body_length_ = p.body_length();
    max_steps_ = std::max(1, int(std::lround(p.task.episode_seconds / dt_)));
    sim_.reset(orientation_);
  }

  // The robot at its initial state with the current design; the step count at 0.
  void reset_robot() {
    sim_.reset(orientation_);
    sim_.joint_angles(q_);
    q_prev_ = q_;
    steps_ = 0;
  }
  // cos d_i, sin d_i | q_j | qdot_j into obs; returns the count written.
  int observe_robot(double* obs) const {
    return write_robot_observation(orientation_, q_, q_prev_, dt_, obs);
  }
  // Joint references for `action`, held by the servos from now on.
  void apply_action(const double* action) {
    joint_references(sim_.model().project(), action, refs_);
    sim_.set_targets(refs_);
  }
  // After a control period's physics: counts the step, keeps the angles.
  void end_control_step() {
    ++steps_;
    q_prev_.swap(q_);
    sim_.joint_angles(q_);
  }
  bool out_of_time() const { return steps_ >= max_steps_; }
  // The simulation diverged during this control step: the task notes it.
  virtual void diverged() = 0;

  std::shared_ptr<const SimModel> owned_;
  Simulator sim_;
  std::vector<double> orientation_;
  int links_ = 0, joints_ = 0;
  double dt_ = 0.5, body_length_ = 0.3;
  int max_steps_ = 60, steps_ = 0;
  std::vector<double> q_, q_prev_, refs_;
  mutable std::vector<LinkPose> poses_;
};

}  // namespace squama
