// Adam as PyTorch implements it (bias-corrected moments, eps added to the
// corrected root), over one flat parameter vector.
#pragma once

#include <Eigen/Dense>

namespace squama {

struct AdamState {
  Eigen::VectorXd m, v;  // first and second moments
  long t = 0;            // steps taken
};

struct AdamSettings {
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-5;  // CleanRL's PPO value (PyTorch's default is 1e-8)
};

AdamState make_adam(int params);
// One step: p -= lr * mhat / (sqrt(vhat) + eps).
void adam_step(AdamState& s, const AdamSettings& cfg, double lr, const Eigen::VectorXd& grad,
               Eigen::VectorXd& params);

}  // namespace squama
