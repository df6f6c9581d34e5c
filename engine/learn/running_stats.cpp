#include "engine/learn/running_stats.h"

#include <algorithm>
#include <cmath>

namespace squama {

void RunningMeanStd::update(const Eigen::Ref<const Eigen::MatrixXd>& batch) {
  const double n = double(batch.cols());
  if (n == 0) return;
  Eigen::VectorXd bmean = batch.rowwise().mean();
  Eigen::VectorXd bvar = (batch.colwise() - bmean).array().square().rowwise().sum() / n;
  Eigen::VectorXd delta = bmean - mean;
  const double total = count + n;
  mean += delta * (n / total);
  var = (var * count + bvar * n + delta.cwiseProduct(delta) * (count * n / total)) / total;
  count = total;
}

void ObsNormalizer::apply(const double* x, double* out) const {
  for (int i = 0; i < stats.mean.size(); ++i)
    out[i] = is_fixed(i) ? x[i] : std::clamp((x[i] - stats.mean[i]) / std::sqrt(stats.var[i] + epsilon), -clip, clip);
}

void ObsNormalizer::update(const Eigen::Ref<const Eigen::MatrixXd>& batch) {
  stats.update(batch);
  pin_fixed();
}

void ObsNormalizer::pin_fixed() {
  for (int i = 0; i < stats.mean.size(); ++i)
    if (is_fixed(i)) stats.mean[i] = 0.0, stats.var[i] = 1.0;
}

void ObsNormalizer::fix_leading(int count) {
  fixed.assign(static_cast<size_t>(stats.mean.size()), 0);
  for (int i = 0; i < std::min<int>(count, static_cast<int>(stats.mean.size())); ++i) fixed[static_cast<size_t>(i)] = 1;
  pin_fixed();
}

double RewardScaler::scale(double reward) const {
  return std::clamp(reward / std::sqrt(stats.var[0] + epsilon), -clip, clip);
}

}  // namespace squama
