// The friction's velocity derivative in the implicit step (planar mode):
// A -= h Jc^T (df/dv) Jc for every contact point, with Jc the point's 2 x n
// velocity Jacobian. Simbody side: engine/sim/*.cpp only.
#pragma once

#include "engine/sim/sim_state.h"

namespace squama {

// Adds the term to s.A. Needs the friction samples of the current state (the
// friction element computed them at Stage::Dynamics) and the link origins and
// joint axes of update_planar_kinematics().
void add_implicit_friction(const SimModel& model, double h, SimState& s);

}  // namespace squama
