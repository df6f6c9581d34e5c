#include "engine/learn/adam.h"

#include <cmath>

namespace squama {

AdamState make_adam(int params) {
  AdamState s;
  s.m = Eigen::VectorXd::Zero(params);
  s.v = Eigen::VectorXd::Zero(params);
  return s;
}

void adam_step(AdamState& s, const AdamSettings& cfg, double lr, const Eigen::VectorXd& g,
               Eigen::VectorXd& p) {
  ++s.t;
  s.m = cfg.beta1 * s.m + (1.0 - cfg.beta1) * g;
  s.v = cfg.beta2 * s.v + (1.0 - cfg.beta2) * g.cwiseProduct(g);
  const double bc1 = 1.0 - std::pow(cfg.beta1, double(s.t));
  const double bc2 = 1.0 - std::pow(cfg.beta2, double(s.t));
  const double step = lr / bc1;
  p.array() -= step * s.m.array() / (s.v.array().sqrt() / std::sqrt(bc2) + cfg.eps);
}

}  // namespace squama
