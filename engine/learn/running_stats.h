// Running mean and variance (the parallel Welford merge used by gym's
// RunningMeanStd), and the two normalizers built on it: observations
// (standardize, then clip) and rewards (divide by the std of the discounted
// return, then clip).
#pragma once

#include <Eigen/Dense>

namespace squama {

struct RunningMeanStd {
  Eigen::VectorXd mean, var;
  double count = 1e-4;  // gym's prior count: the first batch dominates

  RunningMeanStd() : RunningMeanStd(0) {}
  explicit RunningMeanStd(int size)
      : mean(Eigen::VectorXd::Zero(size)), var(Eigen::VectorXd::Ones(size)) {}
  // Merges a batch (one column per sample).
  void update(const Eigen::Ref<const Eigen::MatrixXd>& batch);
};

struct ObsNormalizer {
  RunningMeanStd stats;
  double clip = 10.0;
  double epsilon = 1e-8;
  // out = clip((x - mean) / sqrt(var + epsilon), -clip, clip)
  void apply(const double* x, double* out) const;
};

struct RewardScaler {
  RunningMeanStd stats{1};  // of the discounted return
  double gamma = 0.99;
  double clip = 10.0;
  double epsilon = 1e-8;
  double scale(double reward) const;  // clip(reward / sqrt(var + epsilon))
};

}  // namespace squama
