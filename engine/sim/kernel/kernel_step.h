// The planar kernel's step: one pass over flat arrays that does what the
// Simbody path does in planar mode (engine/sim/implicit_step.h), term for
// term: linearly implicit Euler with every force at (q, u), the servo PD
// terms, joint stops, the friction's speed regularization and the body
// contacts treated implicitly, a dense LU with partial pivoting, then the
// semi-implicit update. Kinematics by a forward pass, generalized forces by
// a backward (Newton-Euler) pass, the mass matrix from the link poses.
#pragma once

#include "engine/sim/kernel/kernel_state.h"

namespace squama::kernel {

// Sizes the state's find_contacts buffers for `m` (once, before stepping).
void prepare_state(const KernelModel& m, State& s);

// Link and object poses, velocities and hinge locations at (q, u).
void update_kinematics(const KernelModel& m, State& s);

// Generalized force f = J^T (applied) - C(q, u) at the state, with the
// friction samples and body contacts in s (needs update_kinematics).
void generalized_force(const KernelModel& m, State& s);

// The mass matrix at the state's kinematics into s.mass.
void mass_matrix(const KernelModel& m, State& s);

// One step of m.h toward s.targets. Divergence is the caller's to check.
void step(const KernelModel& m, State& s);

// The friction force per ground contact at the state (model contact order).
void ground_forces(const KernelModel& m, State& s);

// The body contacts pressing at the state, into s.contact[0, s.contact_count).
void body_contact_forces(const KernelModel& m, State& s);

double kinetic_energy(const KernelModel& m, State& s);

}  // namespace squama::kernel
