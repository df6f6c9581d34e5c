// One simulated robot (per worker): a thin owner of its state (SimState) on a
// shared SimModel. The concerns are free functions over plain state in their
// own files: initial_state (reset), implicit_step and implicit_friction (the
// integrator), divergence (diagnostics), link_kinematics (observations).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "engine/model/rest_pose.h"
#include "engine/sim/divergence.h"
#include "engine/sim/sim_model.h"

namespace squama {

struct SimState;  // engine/sim/sim_state.h
namespace kernel {
struct State;  // engine/sim/kernel/kernel_state.h
}

// A simulator's whole state in the engines' shared coordinate order (per
// root: theta, x, y; per hinge: its angle; objects last): for the engine
// equivalence tests, and to start both engines from one state.
struct SimSnapshot {
  double time = 0.0;
  std::vector<double> q, u;                // rad, m; rad/s, m/s
  std::vector<double> setpoint, integral;  // per joint: the servo's slewed setpoint and error integral
  std::vector<double> targets;             // per joint
};

// What the last step solved (implicit Euler): the mass matrix, the
// generalized force at (q, u), the implicit system A du = rhs as solved and
// its solution.
struct StepTerms {
  Eigen::MatrixXd mass, system;
  Eigen::VectorXd force, rhs, du;
};

class Simulator {
 public:
  explicit Simulator(const SimModel& model);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  const SimModel& model() const { return *model_; }
  // The engine that steps it (the model's).
  SimEngine engine() const { return model_->engine(); }

  // The one way to start a run (like MuJoCo's mj_resetData before a
  // rollout): a fresh copy of the model's default state, the scale
  // orientation d_i [rad] of every link (the design), then the project's
  // initial state (rest joint angles, initial pose and velocities), time 0,
  // servo setpoints and targets at the rest angles. Nothing of an earlier run
  // survives, so what follows is a function of the design alone. Throws
  // UserError for a wrong count or a non-finite orientation.
  void reset(const std::vector<double>& orientation);
  // reset(orientation()): the same design again (initially the project's).
  void reset() { reset(std::vector<double>(orientation())); }
  // The design of the current run [rad], one per link.
  const std::vector<double>& orientation() const;
  // Puts [[world.object]] k's frame at `position` [m] with `heading` [rad],
  // at rest: after reset(), before the first step (a seeded start).
  void place_object(int k, Vec2 position, double heading);
  // Servo targets [rad] per joint, clamped to the joint limits.
  void set_targets(const std::vector<double>& targets);

  // One fixed step of simulation.time_step: linearly implicit Euler. Every
  // force is evaluated at (q, u); the servo PD terms, joint stops and the
  // friction's velocity derivative are treated implicitly, so the stiff parts
  // (servo damping ~ I/kd ~ 1 ms, friction near rest ~ eps/(mu g) ~ 1 ms)
  // stay stable and accurate at 1 ms. Throws SimulationDiverged.
  void step();
  void run(long steps) {
    for (long i = 0; i < steps; ++i) step();
  }

  double time() const;
  long steps_taken() const;

  // Observations (each realizes the state as needed).
  void link_poses(std::vector<LinkPose>& out) const;
  // Height [m] of each link's origin above the ground (0 in planar mode).
  void link_heights(std::vector<double>& out) const;
  void link_transforms(std::vector<LinkPose3>& out) const;  // planar mode: z = the body origin's height
  void link_velocities(std::vector<Vec2>& linear, std::vector<double>& angular) const;
  void joint_angles(std::vector<double>& out) const;
  void joint_rates(std::vector<double>& out) const;
  const std::vector<double>& targets() const;
  Vec2 center_of_mass() const;
  double kinetic_energy() const;
  // Friction force [N, world] per contact point (model().contacts() order).
  void contact_forces(std::vector<Vec2>& out) const;
  // Contact mode: the whole force per contact point (friction + normal) and where it acts.
  void contact_forces_3d(std::vector<ContactForce3>& out) const;
  // Planar mode: the pose of each [[world.object]]'s frame.
  void object_poses(std::vector<LinkPose>& out) const;
  // Planar body contact: the contacts pressing at this state (links with
  // links and obstacles), with their forces.
  void body_contacts(std::vector<BodyContactForce>& out) const;
  // Diagnostics: the mass matrix from Simbody and, in planar mode, the one the
  // stepper computes from link poses (they agree to rounding). Simbody only.
  void mass_matrices(Eigen::MatrixXd& simbody, Eigen::MatrixXd& planar);

  // Engine equivalence (planar mode, implicit_euler): the state, a state to
  // continue from (after reset(), which sets the design), and what the last
  // step solved.
  SimSnapshot snapshot() const;
  void restore(const SimSnapshot& snapshot);
  // The planar kernel forms the bare mass matrix only when asked (Simbody's
  // step always does): call record_step_terms() before the step to inspect.
  void record_step_terms(bool on = true);
  StepTerms last_step_terms() const;

 private:
  const SimModel* model_;
  std::unique_ptr<SimState> s_;          // Simbody
  std::unique_ptr<kernel::State> k_;     // the planar kernel
  std::vector<double> orientation_;      // the design of the current run
  mutable std::vector<double> targets_;  // the kernel's targets, as a vector
};

}  // namespace squama
