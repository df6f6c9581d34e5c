// The integrator: one fixed step of linearly implicit Euler. Every force is
// evaluated at (q, u); the servo PD terms, joint stops and the friction's
// velocity derivative are treated implicitly. Simbody side: engine/sim/*.cpp
// only.
#pragma once

#include "engine/sim/sim_state.h"

namespace squama {

// Advances s by the project's simulation.time_step toward s.targets (the
// caller holds the model's Exclusive and checks for divergence after).
void implicit_step(const SimModel& model, SimState& s);

// The stepping pieces both integrators share, each for the state as it is:
// M u' = f, the generalized applied minus inertial force, by inverse dynamics
// with u' = 0 (realizes Dynamics; cheaper than forward dynamics) ...
void generalized_force(const SimModel& model, SimState& s, Eigen::VectorXd& f);
// ... the mass matrix M(q) (planar mode: formed by planar_mass_matrix) ...
void mass_matrix(const SimModel& model, SimState& s, Eigen::MatrixXd& M);
// ... and, on A = M, the implicit servo and joint-stop terms with
// coefficient c: A(k, k) += c (d + c kk), where kk (the negated stiffness
// d tau / dq per joint, as ServoTorque::implicit_k) is returned in s.stiffness.
void add_implicit_servo(const SimModel& model, double c, SimState& s);

// Planar mode: each link's origin and each joint's axis location in the world
// (s.origin, s.joint_world), the inputs of the planar mass matrix and of the
// friction Jacobian. Needs Stage::Position.
void update_planar_kinematics(const SimModel& model, SimState& s);

}  // namespace squama
