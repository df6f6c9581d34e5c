#include "engine/sim/point_jacobian.h"

#include "engine/sim/sim_model.h"
#include "engine/sim/sim_model_impl.h"

namespace squama {

void point_jacobian(const SimModel& model, const SimState& s, int link, Vec2 pw,
                    Eigen::MatrixXd& Jc, std::vector<int>& cols) {
  const SimModelImpl& m = model.impl();
  cols.clear();
  const int ru = m.root_u[link];
  const int root = m.root_of[link];
  const Vec2 o = s.origin[root];
  Jc(0, ru) = -(pw.y - o.y);
  Jc(1, ru) = pw.x - o.x;
  Jc(0, ru + 1) = 1.0;
  Jc(1, ru + 1) = 0.0;
  Jc(0, ru + 2) = 0.0;
  Jc(1, ru + 2) = 1.0;
  cols.insert(cols.end(), {ru, ru + 1, ru + 2});
  for (int j : m.joints_to_root[link]) {
    const int k = m.joint_u[j];
    Jc(0, k) = -(pw.y - s.joint_world[j].y);
    Jc(1, k) = pw.x - s.joint_world[j].x;
    cols.push_back(k);
  }
}

}  // namespace squama
