// The mass matrix of a planar tree in squama's generalized coordinates (per
// body root: theta, x, y of its origin; per hinge: its angle), computed from
// link poses: M = sum_b m_b Jv_b^T Jv_b + I_b Jw_b^T Jw_b, where a column of
// link b's Jacobians is non-zero only for its own root and the joints on its
// path to the root. About 1 kflop for five links, against ~35 k instructions for
// Simbody's general calcM (which multiplies by M once per column).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/util/vec2.h"

namespace squama {

struct PlanarLinkInertia {
  double mass = 0.0;     // kg
  double inertia = 0.0;  // kg m^2 about the link origin (its centre of mass), z axis
  int root_u = 0;        // first of the root's (theta, x, y) columns
  int root = 0;          // the root link
  std::vector<int> joints;  // joints on the path to the root
};

// origin: per link centre of mass (world, m); joint_world: per joint axis
// location; joint_u: per joint column. M must be n x n; it is overwritten.
void planar_mass_matrix(const std::vector<PlanarLinkInertia>& links, const std::vector<Vec2>& origin,
                        const std::vector<Vec2>& joint_world, const std::vector<int>& joint_u,
                        Eigen::MatrixXd& M, std::vector<int>& columns_work);

}  // namespace squama
