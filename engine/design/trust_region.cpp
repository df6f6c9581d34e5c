#include "engine/design/trust_region.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/util/angles.h"

namespace squama {

int failure_tolerance(const TrustRegionSettings& s, int dims) {
  return s.failure_tolerance > 0 ? s.failure_tolerance : std::max(4, dims);
}

bool update_trust_region(TrustRegionState& st, const TrustRegionSettings& s, int dims, double round_best) {
  const bool improved = !std::isfinite(st.best) || round_best > st.best + 1e-3 * std::abs(st.best);
  if (improved) {
    ++st.successes;
    st.failures = 0;
  } else {
    ++st.failures;
    st.successes = 0;
  }
  if (st.successes >= s.success_tolerance) {
    st.length = std::min(2.0 * st.length, s.length_max);
    st.successes = 0;
  } else if (st.failures >= failure_tolerance(s, dims)) {
    st.length *= 0.5;
    st.failures = 0;
  }
  st.best = std::max(st.best, round_best);
  return st.length < s.length_min;
}

std::vector<double> region_sides(double length, const std::vector<double>& ls) {
  double log_mean = 0.0;
  for (double l : ls) log_mean += std::log(l);
  log_mean /= static_cast<double>(std::max<size_t>(ls.size(), 1));
  std::vector<double> sides;
  for (double l : ls) sides.push_back(std::min(length * l / std::exp(log_mean), 1.0));
  return sides;
}

Eigen::MatrixXd region_candidates(const std::vector<double>& centre, const std::vector<double>& sides, int count,
                                  Rng& rng) {
  const int k = static_cast<int>(centre.size());
  Eigen::MatrixXd X(count, k);
  for (int c = 0; c < count; ++c)
    for (int i = 0; i < k; ++i) X(c, i) = wrap_two_pi(centre[i] + 2.0 * kPi * sides[i] * (rng.uniform() - 0.5));
  return X;
}

Eigen::MatrixXd latin_hypercube(int count, int dims, Rng& rng) {
  Eigen::MatrixXd X(count, dims);
  std::vector<int> perm(count);
  for (int i = 0; i < dims; ++i) {
    std::iota(perm.begin(), perm.end(), 0);
    for (int j = count - 1; j > 0; --j) std::swap(perm[j], perm[rng.below(static_cast<std::uint64_t>(j) + 1)]);
    for (int c = 0; c < count; ++c) X(c, i) = 2.0 * kPi * (perm[c] + rng.uniform()) / count;
  }
  return X;
}

}  // namespace squama
