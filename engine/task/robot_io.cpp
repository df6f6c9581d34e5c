#include "engine/task/robot_io.h"

#include <algorithm>
#include <cmath>

namespace squama {

int write_robot_observation(const std::vector<double>& orientation, const std::vector<double>& q,
                            const std::vector<double>& q_prev, double dt, double* obs) {
  int k = 0;
  for (double d : orientation) obs[k++] = std::cos(d);
  for (double d : orientation) obs[k++] = std::sin(d);
  for (double v : q) obs[k++] = v;
  for (size_t j = 0; j < q.size(); ++j) obs[k++] = (q[j] - q_prev[j]) / dt;
  return k;
}

void joint_references(const Project& p, const double* action, std::vector<double>& out) {
  out.resize(p.joints.size());
  for (size_t j = 0; j < p.joints.size(); ++j) {
    const Joint& jt = p.joints[j];
    const double a = std::clamp(action[j], -1.0, 1.0);
    out[j] = 0.5 * (jt.lower + jt.upper) + 0.5 * (jt.upper - jt.lower) * a;
  }
}

}  // namespace squama
