#include "engine/sim/planar_mass_matrix.h"

#include "engine/util/check.h"

namespace squama {

void planar_mass_matrix(const std::vector<PlanarLinkInertia>& links, const std::vector<Vec2>& origin,
                        const std::vector<Vec2>& joint_world, const std::vector<int>& joint_u,
                        Eigen::MatrixXd& M, std::vector<int>& cols) {
  M.setZero();
  // Per link: rotation columns (root theta and each joint on the path) move the
  // centre c as z x (c - pivot) and turn the link at unit rate; the root's x, y
  // columns translate it.
  double jx[64], jy[64];
  for (size_t b = 0; b < links.size(); ++b) {
    const PlanarLinkInertia& l = links[b];
    SQUAMA_ASSERT(l.joints.size() < 63, "planar chains up to 62 joints deep");
    const Vec2 c = origin[b];
    cols.clear();
    int n = 0;
    auto rotation = [&](int col, Vec2 pivot) {
      cols.push_back(col);
      jx[n] = -(c.y - pivot.y);
      jy[n] = c.x - pivot.x;
      ++n;
    };
    rotation(l.root_u, origin[l.root]);
    for (int j : l.joints) rotation(joint_u[j], joint_world[j]);
    const int rotations = n;
    for (int a = 0; a < rotations; ++a) {
      for (int k = 0; k < rotations; ++k)
        M(cols[a], cols[k]) += l.mass * (jx[a] * jx[k] + jy[a] * jy[k]) + l.inertia;
      // Coupling with the root translations (unit columns).
      M(cols[a], l.root_u + 1) += l.mass * jx[a];
      M(l.root_u + 1, cols[a]) += l.mass * jx[a];
      M(cols[a], l.root_u + 2) += l.mass * jy[a];
      M(l.root_u + 2, cols[a]) += l.mass * jy[a];
    }
    M(l.root_u + 1, l.root_u + 1) += l.mass;
    M(l.root_u + 2, l.root_u + 2) += l.mass;
  }
}

}  // namespace squama
