// The trust region's bookkeeping (TuRBO-1) and its sampling box on the torus.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "engine/design/trust_region.h"
#include "engine/util/angles.h"

using namespace squama;

TEST_CASE("trust region: doubles after 3 improvements, halves after max(4, dims) failures, restarts below the minimum") {
  TrustRegionSettings s;  // 0.8, 2^-7, 1.6, 3, max(4, k)
  TrustRegionState st;
  st.length = s.length_init;
  st.best = 1.0;
  for (double y : {1.1, 1.2, 1.3}) CHECK_FALSE(update_trust_region(st, s, 3, y));
  CHECK(st.length == 1.6);
  for (double y : {1.4, 1.5, 1.6}) update_trust_region(st, s, 3, y);
  CHECK(st.length == 1.6);  // capped at length_max
  CHECK(failure_tolerance(s, 3) == 4);
  CHECK(failure_tolerance(s, 6) == 6);
  for (int i = 0; i < 3; ++i) update_trust_region(st, s, 3, 1.6);  // no improvement
  CHECK(st.length == 1.6);
  update_trust_region(st, s, 3, 1.6);
  CHECK(st.length == 0.8);
  // A tiny gain (below 1e-3 relative) is a failure too.
  for (int i = 0; i < 4; ++i) update_trust_region(st, s, 3, 1.6 * (1 + 1e-4));
  CHECK(st.length == 0.4);
  int rounds = 0;
  while (!update_trust_region(st, s, 3, 0.0)) ++rounds;
  CHECK(st.length < s.length_min);
  CHECK(rounds == 4 * 6 - 1);  // 0.4 -> 2^-8 takes six halvings of four failures each
}

TEST_CASE("trust region: candidates stay in the box, wrapping across a full turn") {
  Rng rng(2);
  const std::vector<double> centre{0.05, 3.0};
  const std::vector<double> sides = region_sides(0.2, {1.0, 4.0});
  CHECK(sides[0] * sides[1] == Approx(0.2 * 0.2));  // volume kept
  CHECK(sides[1] == Approx(4.0 * sides[0]));      // longer along the longer lengthscale
  const Eigen::MatrixXd C = region_candidates(centre, sides, 2000, rng);
  int wrapped = 0;
  for (Eigen::Index r = 0; r < C.rows(); ++r)
    for (int i = 0; i < 2; ++i) {
      REQUIRE(C(r, i) >= 0.0);
      REQUIRE(C(r, i) < 2 * kPi);
      const double delta = std::remainder(C(r, i) - centre[i], 2 * kPi);
      CHECK(std::abs(delta) <= kPi * sides[i] + 1e-12);
      wrapped += i == 0 && C(r, i) > kPi;
    }
  CHECK(wrapped > 200);  // the first box straddles 0: part of it lies just below 2 pi
  const std::vector<double> whole = region_sides(1.6, {1.0, 1.0});
  CHECK(whole[0] == 1.0);  // never more than a full turn
}

TEST_CASE("trust region: a Latin hypercube puts one point in every stratum of every dimension") {
  Rng rng(4);
  const int n = 16;
  const Eigen::MatrixXd X = latin_hypercube(n, 3, rng);
  for (int i = 0; i < 3; ++i) {
    std::set<int> strata;
    for (int r = 0; r < n; ++r) strata.insert(static_cast<int>(X(r, i) / (2 * kPi) * n));
    CHECK(strata.size() == static_cast<size_t>(n));
  }
}
