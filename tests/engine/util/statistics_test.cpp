// Reference values computed independently (Python, no shared code): Welch t and
// df by the textbook formulas, p by numerical integration of Student's t
// density; Mann-Whitney p by enumerating every assignment of the pooled values.
#include "engine/util/statistics.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace squama;

TEST_CASE("statistics: mean and sample standard deviation (n - 1)") {
  CHECK(mean_of({1, 2, 3, 4}) == 2.5);
  CHECK(sample_std({2, 4, 4, 4, 5, 5, 7, 9}) == Approx(std::sqrt(32.0 / 7.0)));
  CHECK(sample_std({5}) == 0.0);
  CHECK(mean_of({}) == 0.0);
}

TEST_CASE("statistics: the incomplete beta function and Student's t tails match known values") {
  CHECK(incomplete_beta(2, 3, 0.5) == Approx(0.6875));  // 11/16
  CHECK(incomplete_beta(1, 1, 0.3) == Approx(0.3));
  CHECK(student_t_two_sided_p(1.0, 1.0) == Approx(0.5));  // Cauchy: P(|T| > 1) = 1/2
  CHECK(student_t_two_sided_p(2.776445, 4) == Approx(0.05).epsilon(1e-4));
  CHECK(student_t_two_sided_p(2.228139, 10) == Approx(0.05).epsilon(1e-4));
  CHECK(student_t_two_sided_p(0.0, 3) == Approx(1.0));
}

TEST_CASE("statistics: Welch's t-test on equal and unequal variances") {
  const WelchTest w = welch_t_test({1, 2, 3}, {4, 5, 6});
  REQUIRE(w.defined);
  CHECK(w.t == Approx(-3.674235));
  CHECK(w.df == Approx(4.0));
  CHECK(w.p == Approx(0.021312).epsilon(1e-4));
  CHECK(w.hedges_g == Approx(-3.0 * (1 - 3.0 / 15.0)));  // d = -3, corrected by 1 - 3 / (4 * 6 - 9)
  const WelchTest u = welch_t_test({1.0, 2.5, 3.1, 4.8, 5.0}, {2, 4, 6, 8, 10, 12});
  CHECK(u.t == Approx(-2.188715));
  CHECK(u.df == Approx(7.156720));
  CHECK(u.p == Approx(0.063965).epsilon(1e-4));
  // README's I robot: the Fig. 6 speed of trust_region against fixed_rl, seeds 1-3 (4 digits).
  const WelchTest i = welch_t_test({0.1058, 0.1089, 0.1236}, {0.1520, 0.1064, 0.1335});
  CHECK(i.t == Approx(-1.246417));
  CHECK(i.df == Approx(2.667888));
  CHECK(i.p == Approx(0.310851).epsilon(1e-4));
  CHECK_FALSE(welch_t_test({1}, {2, 3}).defined);
  CHECK_FALSE(welch_t_test({1, 1}, {2, 2}).defined);  // no variance: no test
}

TEST_CASE(
    "statistics: the exact Mann-Whitney U, ties at mid-ranks, and its floor for 3 against 3") {
  const MannWhitneyTest m = mann_whitney_u({1, 2, 3}, {4, 5, 6});
  CHECK(m.u == 0.0);
  CHECK(m.p == Approx(0.1));  // 2 of the 20 assignments are as extreme
  CHECK(m.min_p == Approx(0.1));
  CHECK(m.rank_biserial == -1.0);
  const MannWhitneyTest t = mann_whitney_u({1, 1, 2}, {1, 2, 2});
  CHECK(t.u == 3.0);
  CHECK(t.p == Approx(1.0));
  const MannWhitneyTest k = mann_whitney_u({3, 5, 9, 10}, {1, 2, 4, 6, 7});
  CHECK(k.u == 15.0);
  CHECK(k.p == Approx(0.285714).epsilon(1e-5));
  CHECK(k.rank_biserial == Approx(2.0 * 15 / 20 - 1));
  CHECK_FALSE(mann_whitney_u({}, {1}).defined);
  // Large groups fall back to the normal approximation, and agree with the exact test's trend.
  std::vector<double> a, b;
  for (int i = 0; i < 15; ++i) a.push_back(i), b.push_back(i + 5.5);
  const MannWhitneyTest big = mann_whitney_u(a, b);
  CHECK(big.p > 0.0);
  CHECK(big.p < 0.05);
}
