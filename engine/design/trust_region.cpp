#include "engine/design/trust_region.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/util/angles.h"

namespace squama {

TrustRegionSettings search_region_defaults() {
  TrustRegionSettings s;
  s.side_init = 0.8 * 2.0 * kPi;
  s.side_min = 2.0 * kPi / 128.0;
  s.side_max = 1.6 * 2.0 * kPi;
  return s;
}

TrustRegionSettings codesign_region_defaults() {
  TrustRegionSettings s;
  s.side_init = deg_to_rad(30.0);
  s.side_min = 2.0 * kPi / 128.0;
  s.side_max = deg_to_rad(90.0);
  return s;
}

TrustRegionSettings with_defaults(const TrustRegionSettings& given, const TrustRegionSettings& defaults) {
  TrustRegionSettings s = given;
  if (s.side_init <= 0) s.side_init = defaults.side_init;
  if (s.side_min <= 0) s.side_min = std::min(defaults.side_min, s.side_init);
  if (s.side_max <= 0) s.side_max = std::max(defaults.side_max, s.side_init);
  return s;
}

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
    st.length = std::min(2.0 * st.length, s.side_max);
    st.successes = 0;
  } else if (st.failures >= failure_tolerance(s, dims)) {
    st.length *= 0.5;
    st.failures = 0;
  }
  st.best = std::max(st.best, round_best);
  return st.length < s.side_min;
}

std::vector<double> region_sides(double length, const std::vector<double>& ls, double side_max) {
  double log_mean = 0.0;
  for (double l : ls) log_mean += std::log(l);
  log_mean /= static_cast<double>(std::max<size_t>(ls.size(), 1));
  std::vector<double> sides;
  const double cap = std::min(side_max, 2.0 * kPi);
  for (double l : ls) sides.push_back(std::min(length * l / std::exp(log_mean), cap));
  return sides;
}

Eigen::MatrixXd region_candidates(const std::vector<double>& centre, const std::vector<double>& sides, int count,
                                  Rng& rng) {
  const int k = static_cast<int>(centre.size());
  Eigen::MatrixXd X(count, k);
  for (int c = 0; c < count; ++c)
    for (int i = 0; i < k; ++i) X(c, i) = wrap_two_pi(centre[i] + sides[i] * (rng.uniform() - 0.5));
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
