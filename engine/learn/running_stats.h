// Running mean and variance (the parallel Welford merge used by gym's
// RunningMeanStd), and the two normalizers built on it: observations
// (standardize, then clip) and rewards (divide by the std of the discounted
// return, then clip).
#pragma once

#include <Eigen/Dense>
#include <vector>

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

// Entries marked `fixed` (the design inputs cos d_i, sin d_i of a shared
// co-design controller) have a fixed scaling: they pass through unchanged and
// their statistics stay at mean 0, variance 1 whatever the data. Running
// statistics of an input that is constant on one design would collapse to
// ~1e-9 and turn a design 10 deg away into +-clip.
struct ObsNormalizer {
  RunningMeanStd stats;
  double clip = 10.0;
  double epsilon = 1e-8;
  std::vector<unsigned char> fixed;  // per entry, 1 = fixed scaling; empty = none
  // out = clip((x - mean) / sqrt(var + epsilon), -clip, clip); out = x where fixed
  void apply(const double* x, double* out) const;
  // Merges a batch (one column per sample) into the statistics of the entries
  // that are not fixed.
  void update(const Eigen::Ref<const Eigen::MatrixXd>& batch);
  // Marks the first `count` entries fixed.
  void fix_leading(int count);
  // Puts the fixed entries' statistics back to mean 0, variance 1 (after
  // statistics were read from a file).
  void pin_fixed();
  bool is_fixed(int i) const { return i < static_cast<int>(fixed.size()) && fixed[static_cast<size_t>(i)] != 0; }
};

struct RewardScaler {
  RunningMeanStd stats{1};  // of the discounted return
  double gamma = 0.99;
  double clip = 10.0;
  double epsilon = 1e-8;
  double scale(double reward) const;  // clip(reward / sqrt(var + epsilon))
};

}  // namespace squama
