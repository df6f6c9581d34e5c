// The second-order integrator: one fixed step of ROS2 (Verwer, Spee, Blom and
// Hundsdorfer 1999), a two-stage Rosenbrock-W method, L-stable and second
// order for any Jacobian approximation. Both stages solve with one factored
//   W = M + gamma h (d + gamma h k) P - gamma h Jc^T D Jc,
// the matrix implicit_step() factors with gamma = 1 (servo P and D terms,
// joint stops, the friction's velocity derivative), so the cost is a second
// force evaluation per step.
//
// Measured (`squama bench accuracy`): second order where the friction is
// smooth (isotropic scales: 24-58x closer to the converged answer than implicit
// Euler at 1 ms), but anisotropic friction has a kink at zero sliding speed
// (the force's slope differs forward and back), every contact point crosses it
// twice a gait cycle, and there ROS2 is first order with a larger error than
// implicit Euler. Hence it is an option, not the default. Simbody side:
// engine/sim/*.cpp only.
#pragma once

#include "engine/sim/sim_state.h"

namespace squama {

// Advances s by the project's simulation.time_step toward s.targets (the
// caller holds the model's Exclusive and checks for divergence after).
void rosenbrock2_step(const SimModel& model, SimState& s);

}  // namespace squama
