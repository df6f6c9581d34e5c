// The trust region's bookkeeping (TuRBO-1) and its sampling box on the torus.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "engine/design/design_method.h"
#include "engine/design/trust_region.h"
#include "engine/util/angles.h"

using namespace squama;

TEST_CASE("trust region: doubles after 3 improvements, halves after max(4, dims) failures, restarts below the minimum") {
  const TrustRegionSettings s = search_region_defaults();  // 288, 2.8125, 576 deg, 3, max(4, k)
  const double turn = 2 * kPi;
  TrustRegionState st;
  st.length = s.side_init;
  st.best = 1.0;
  for (double y : {1.1, 1.2, 1.3}) CHECK_FALSE(update_trust_region(st, s, 3, y));
  CHECK(st.length == Approx(1.6 * turn));
  for (double y : {1.4, 1.5, 1.6}) update_trust_region(st, s, 3, y);
  CHECK(st.length == Approx(1.6 * turn));  // capped at side_max
  CHECK(failure_tolerance(s, 3) == 4);
  CHECK(failure_tolerance(s, 6) == 6);
  for (int i = 0; i < 3; ++i) update_trust_region(st, s, 3, 1.6);  // no improvement
  CHECK(st.length == Approx(1.6 * turn));
  update_trust_region(st, s, 3, 1.6);
  CHECK(st.length == Approx(0.8 * turn));
  // A tiny gain (below 1e-3 relative) is a failure too.
  for (int i = 0; i < 4; ++i) update_trust_region(st, s, 3, 1.6 * (1 + 1e-4));
  CHECK(st.length == Approx(0.4 * turn));
  int rounds = 0;
  while (!update_trust_region(st, s, 3, 0.0)) ++rounds;
  CHECK(st.length < s.side_min);
  CHECK(rounds == 4 * 6 - 1);  // 0.4 -> 2^-8 takes six halvings of four failures each
}

TEST_CASE("trust region: candidates stay in the box, wrapping across a full turn") {
  Rng rng(2);
  const std::vector<double> centre{0.05, 3.0};
  const std::vector<double> sides = region_sides(0.2 * 2 * kPi, {1.0, 4.0}, 2 * kPi);
  CHECK(sides[0] * sides[1] == Approx(std::pow(0.2 * 2 * kPi, 2)));  // volume kept
  CHECK(sides[1] == Approx(4.0 * sides[0]));      // longer along the longer lengthscale
  const Eigen::MatrixXd C = region_candidates(centre, sides, 2000, rng);
  int wrapped = 0;
  for (Eigen::Index r = 0; r < C.rows(); ++r)
    for (int i = 0; i < 2; ++i) {
      REQUIRE(C(r, i) >= 0.0);
      REQUIRE(C(r, i) < 2 * kPi);
      const double delta = std::remainder(C(r, i) - centre[i], 2 * kPi);
      CHECK(std::abs(delta) <= 0.5 * sides[i] + 1e-12);
      wrapped += i == 0 && C(r, i) > kPi;
    }
  CHECK(wrapped > 200);  // the first box straddles 0: part of it lies just below 2 pi
  const std::vector<double> whole = region_sides(1.6 * 2 * kPi, {1.0, 1.0}, 1.6 * 2 * kPi);
  CHECK(whole[0] == 2 * kPi);  // never more than a full turn
  const std::vector<double> capped = region_sides(deg_to_rad(60), {0.01, 100.0}, deg_to_rad(90));
  CHECK(capped[1] == deg_to_rad(90));  // a flat dimension gets no more than side_max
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

TEST_CASE("trust region: in co-design no proposed orientation lies farther than half the maximum side from the centre") {
  // A GP whose lengthscales differ by orders of magnitude (the tail link does
  // not matter) would stretch the region along the flat dimension; the side
  // stays capped at side_max, and the centre is the best design observed.
  TrustRegionSettings s = codesign_region_defaults();  // 30, 2.8125, 90 deg
  s.candidates = 256;
  const std::unique_ptr<DesignMethod> m = make_trust_region_method(3, s, /*local=*/true);
  auto f = [](const DesignVector& d) { return std::cos(d[0] - 1.0) + 0.5 * std::cos(d[1] - 2.0) + 1e-6 * std::cos(d[2]); };
  DesignVector centre{0.3, 0.3, 0.3};
  double centre_score = f(centre);
  m->observe({centre}, {centre_score});
  Rng rng(9);
  double farthest = 0.0;
  for (int round = 0; round < 40; ++round) {
    const DesignVector d = m->propose(1, rng).at(0);
    for (int i = 0; i < 3; ++i) {
      const double off = std::abs(wrap_pi(d[static_cast<size_t>(i)] - centre[static_cast<size_t>(i)]));
      farthest = std::max(farthest, off);
      REQUIRE(off <= 0.5 * s.side_max + 1e-12);
    }
    const double score = f(d);
    m->observe({d}, {score});
    if (score > centre_score) centre = d, centre_score = score;  // the best observed
  }
  CHECK(farthest > 0.3 * s.side_max);  // the bound is not met by never moving
  CHECK(centre_score > f({0.3, 0.3, 0.3}) + 0.5);  // and the search still climbs
}

TEST_CASE("trust region: a refreshed incumbent score decides whether a new design is a success") {
  // Co-design tells the centre again with the current controller's score:
  // a new design is compared with that, not with the stale earlier score.
  TrustRegionSettings s = codesign_region_defaults();
  s.candidates = 64;
  s.success_tolerance = 1;  // one success doubles the side
  const std::unique_ptr<DesignMethod> m = make_trust_region_method(1, s, /*local=*/true);
  m->observe({{0.0}}, {1.0});
  Rng rng(3);
  const double side = m->region_length();
  const DesignVector d = m->propose(1, rng).at(0);
  m->observe({{0.0}, d}, {5.0, 3.0});  // refreshed centre 5 (was 1): 3 is a failure
  CHECK(m->region_length() == side);
  const DesignVector e = m->propose(1, rng).at(0);
  m->observe({{0.0}, e}, {5.0, 6.0});  // beats the refreshed centre: success
  CHECK(m->region_length() == Approx(std::min(2 * side, s.side_max)));
}
