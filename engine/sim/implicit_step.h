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

// Planar mode: each link's origin and each joint's axis location in the world
// (s.origin, s.joint_world), the inputs of the planar mass matrix and of the
// friction Jacobian. Needs Stage::Position.
void update_planar_kinematics(const SimModel& model, SimState& s);

}  // namespace squama
