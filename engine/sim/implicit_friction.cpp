#include "engine/sim/implicit_friction.h"

#include "engine/friction/friction_jacobian.h"
#include "engine/sim/force_elements.h"
#include "engine/sim/point_jacobian.h"
#include "engine/sim/sim_model.h"
#include "engine/sim/sim_model_impl.h"

namespace squama {

void add_implicit_friction(const SimModel& model, double h, SimState& s) {
  // Jc holds the root's (omega, vx, vy) columns and one column per joint on
  // the path to the root (rotation about the joint's axis).
  const SimModelImpl& m = model.impl();
  const std::vector<ContactSample>& samples = m.friction->samples(s.state);
  Eigen::MatrixXd& A = s.A;
  Eigen::MatrixXd& Jc = s.Jc;
  const double eps = model.friction_law().eps;
  for (size_t ci = 0; ci < samples.size(); ++ci) {
    const ContactPoint& c = model.contacts()[ci];
    const ContactSample& cs = samples[ci];
    const Vec2 pw = cs.point;
    Mat2 D = speed_regularization_jacobian(cs.velocity, cs.unit_force, cs.fn, eps);
    std::vector<int>& cols = s.columns;
    point_jacobian(model, s, c.link, pw, Jc, cols);
    // A -= h Jc^T D Jc over the non-zero columns.
    for (int a : cols) {
      const double ax = D.xx * Jc(0, a) + D.xy * Jc(1, a);  // (D Jc)(:, a)
      const double ay = D.yx * Jc(0, a) + D.yy * Jc(1, a);
      for (int b : cols) A(b, a) -= h * (Jc(0, b) * ax + Jc(1, b) * ay);
    }
  }
}

}  // namespace squama
