// What every policy task reads from and writes to the robot: the leading
// observation blocks (design, joint angles, joint rates) and the map from
// actions to joint references. observation_layout.h names the blocks.
#pragma once

#include <vector>

#include "engine/model/project.h"

namespace squama {

// Writes cos d_i, sin d_i (links) | q_j [rad] | qdot_j [rad/s] into obs,
// with qdot the finite difference (q - q_prev) / dt; returns the count.
int write_robot_observation(const std::vector<double>& orientation, const std::vector<double>& q,
                            const std::vector<double>& q_prev, double dt, double* obs);

// Joint references [rad] for actions in [-1, 1] (clipped): the joint limits'
// midpoint plus half range times the action.
void joint_references(const Project& project, const double* action, std::vector<double>& out);

}  // namespace squama
