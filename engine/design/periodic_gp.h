// A Gaussian process on the torus of scale orientations (DESIGN.md
// "Co-design"): a periodic ARD kernel
//   k(a, b) = s2 * exp(-2 * sum_i sin^2((a_i - b_i) / 2) / l_i^2) + noise * [a == b]
// over angles in radians (period 2 pi per dimension), on standardized scores.
// Hyperparameters (log s2, log l_i, log noise) maximize the log marginal
// likelihood (analytic gradient, NLopt L-BFGS, a few deterministic restarts).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "engine/util/rng.h"

namespace squama {

struct GpHyper {
  double log_signal = 0.0;          // log s2 (standardized scores)
  std::vector<double> log_length;   // log l_i, one per dimension
  double log_noise = std::log(1e-3);
};

// Box bounds of the fit, in log space.
struct GpBounds {
  double length_lo = 0.05, length_hi = 20.0;
  double signal_lo = 0.05, signal_hi = 20.0;
  double noise_lo = 1e-6, noise_hi = 0.5;
};

// Noise-free kernel matrix between the rows of A (n x k) and B (m x k).
Eigen::MatrixXd periodic_kernel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const GpHyper& h);

// Log marginal likelihood of standardized y at X; `gradient` (optional) gets
// d/d(log s2, log l_1..k, log noise). -inf when K is not positive definite.
double log_marginal_likelihood(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const GpHyper& h,
                               Eigen::VectorXd* gradient = nullptr);

class PeriodicGp {
 public:
  // Fits the hyperparameters (restarts drawn from rng) and conditions on
  // (X, y). X: one design per row, radians. Needs at least one point.
  PeriodicGp(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, Rng& rng, const GpBounds& bounds = {},
             int restarts = 3);
  // Conditions on (X, y) with given hyperparameters (no fit).
  PeriodicGp(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const GpHyper& hyper);

  const GpHyper& hyper() const { return hyper_; }
  std::vector<double> lengthscales() const;
  int size() const { return static_cast<int>(X_.rows()); }

  // Posterior mean and variance (of the latent function, in score units) at the rows of Xs.
  void predict(const Eigen::MatrixXd& Xs, Eigen::VectorXd& mean, Eigen::VectorXd* variance = nullptr) const;
  // One joint posterior sample at the rows of Xs (score units).
  Eigen::VectorXd sample(const Eigen::MatrixXd& Xs, Rng& rng) const { return samples(Xs, 1, rng).col(0); }
  // `count` independent joint samples (one per column), sharing one factorization.
  Eigen::MatrixXd samples(const Eigen::MatrixXd& Xs, int count, Rng& rng) const;

 private:
  void condition();

  Eigen::MatrixXd X_;
  Eigen::VectorXd y_;  // standardized
  double y_mean_ = 0.0, y_scale_ = 1.0;
  GpHyper hyper_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd alpha_;
};

}  // namespace squama
