// design/design_methods: the proposers behind ask/tell. Uniform random
// designs; global BO's Latin hypercube start, then expected improvement with a
// kriging believer (distinct designs in one batch, near the best); the
// trust region's global start; the name table; and replay (the same scores
// told again give the same proposals: how a search resumes).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "engine/design/design_method.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"

using namespace squama;

namespace {

double bump(const DesignVector& d) {  // one peak at (1, 4)
  return std::cos(d[0] - 1.0) + std::cos(d[1] - 4.0);
}

// Runs `rounds` rounds of `batch` designs against bump(); returns every design proposed.
std::vector<DesignVector> drive(DesignMethod& m, int rounds, int batch, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<DesignVector> all;
  for (int r = 0; r < rounds; ++r) {
    const std::vector<DesignVector> d = m.propose(batch, rng);
    std::vector<double> s;
    for (const DesignVector& x : d) s.push_back(bump(x)), all.push_back(x);
    m.observe(d, s);
  }
  return all;
}

OptimizerSettings settings() {
  OptimizerSettings s;
  s.trust_region.candidates = 256;
  return s;
}

}  // namespace

TEST_CASE("design methods: random designs are uniform on 0..2 pi in every dimension and ignore the scores") {
  std::unique_ptr<DesignMethod> m = make_random_method(3);
  const std::vector<DesignVector> d = drive(*m, 500, 4, 1);
  double mean[3] = {0, 0, 0};
  int low[3] = {0, 0, 0};
  for (const DesignVector& x : d)
    for (int k = 0; k < 3; ++k) {
      CHECK(x[k] >= 0.0);
      CHECK(x[k] < 2 * kPi);
      mean[k] += x[k] / d.size();
      low[k] += x[k] < kPi / 2;
    }
  for (int k = 0; k < 3; ++k) {
    CHECK(mean[k] == Approx(kPi).margin(0.1));        // SE 0.04
    CHECK(low[k] == Approx(d.size() / 4.0).margin(80));  // a quarter below pi/2 (SE 19)
  }
  // Scores told in between change nothing: the same draws as without.
  Rng a(7), b(7);
  std::unique_ptr<DesignMethod> told = make_random_method(3), silent = make_random_method(3);
  told->observe({{1, 2, 3}}, {100.0});
  CHECK(told->propose(4, a) == silent->propose(4, b));
}

TEST_CASE("design methods: global BO starts with a Latin hypercube of 2 x dims designs, then proposes near the best") {
  std::unique_ptr<DesignMethod> m = make_global_bo_method(2, 256);
  const std::vector<DesignVector> d = drive(*m, 10, 2, 3);
  REQUIRE(d.size() == 20);
  // The first four: one per quarter of each dimension (a Latin hypercube).
  for (int k = 0; k < 2; ++k) {
    std::vector<int> strata;
    for (int i = 0; i < 4; ++i) strata.push_back(static_cast<int>(d[i][k] / (kPi / 2)));
    std::sort(strata.begin(), strata.end());
    CHECK(strata == std::vector<int>{0, 1, 2, 3});
  }
  // A batch holds distinct designs (the kriging believer), and the last
  // rounds are close to the peak (2 at the optimum; the initial designs
  // averaged well below).
  for (size_t i = 4; i + 1 < d.size(); i += 2) CHECK(d[i] != d[i + 1]);
  double best = -2;
  for (const DesignVector& x : d) best = std::max(best, bump(x));
  CHECK(best > 1.95);
}

TEST_CASE("design methods: the global trust region begins with a Latin hypercube, then stays inside its region") {
  std::unique_ptr<DesignMethod> m = make_trust_region_method(2, settings().trust_region);
  Rng rng(4);
  const std::vector<DesignVector> first = m->propose(4, rng);
  REQUIRE(first.size() == 4);
  std::vector<double> s;
  for (const DesignVector& x : first) s.push_back(bump(x));
  m->observe(first, s);
  const size_t best = static_cast<size_t>(std::max_element(s.begin(), s.end()) - s.begin());
  const std::vector<DesignVector> next = m->propose(2, rng);
  for (const DesignVector& x : next)
    for (int k = 0; k < 2; ++k)  // within half the largest side of the best design, wrapping
      CHECK(std::abs(wrap_pi(x[k] - first[best][k])) <= 0.5 * settings().trust_region.side_max + 1e-12);
  CHECK(std::isfinite(m->region_length()));
  CHECK(std::isnan(make_random_method(2)->region_length()));  // no region
}

TEST_CASE("design methods: replaying the same scores gives the same proposals, for every method") {
  for (const char* name : {"trust_region", "bo", "random"}) {
    INFO(name);
    std::unique_ptr<DesignMethod> a = make_design_method(name, 2, settings());
    std::unique_ptr<DesignMethod> b = make_design_method(name, 2, settings());
    CHECK(drive(*a, 8, 2, 11) == drive(*b, 8, 2, 11));
    CHECK(a->replayable());
  }
}

TEST_CASE("design methods: the names, their _rl and _shared spellings, and a user error for any other") {
  CHECK(std::isnan(make_design_method("random_shared", 1, settings())->region_length()));
  CHECK(std::isfinite(make_design_method("trust_region", 1, settings())->region_length()));
  for (const char* name : {"bo_rl", "bo_shared", "random_rl"}) CHECK(make_design_method(name, 1, settings()));
  CHECK_THROWS_AS(make_design_method("annealing", 1, settings()), UserError);
  CHECK_THROWS_WITH(make_design_method("nlopt", 1, settings()), Catch::Contains("trust_region, bo, random, nlopt"));
}
