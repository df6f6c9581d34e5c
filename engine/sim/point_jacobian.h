// Planar mode: the velocity of a point fixed to a link as a linear map of the
// generalized speeds, v = J u, non-zero only on the root's (omega, vx, vy)
// and on each joint from the link up to its root. Simbody side: engine/sim/*.cpp only.
#pragma once

#include "engine/sim/sim_state.h"

namespace squama {

// Writes rows 0 (vx) and 1 (vy) of J into the columns listed in `cols` of Jc
// (2 x nu); other columns are left as they were. Needs s.origin and
// s.joint_world (update_planar_kinematics).
void point_jacobian(const SimModel& model, const SimState& s, int link, Vec2 point,
                    Eigen::MatrixXd& Jc, std::vector<int>& cols);

}  // namespace squama
