#include "engine/learn/evaluate.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "engine/task/point_mass_navigation.h"

using namespace squama;

namespace {

ActionRule pd() {
  return [](const double* obs, double* a) {
    a[0] = 3.0 * obs[0] - 2.0 * obs[2];
    a[1] = 3.0 * obs[1] - 2.0 * obs[3];
  };
}

}  // namespace

TEST_CASE("evaluate: episode k depends on (seed, k) only, not on how many episodes run") {
  PointMassNavigation env;
  const Evaluation four = evaluate(env, pd(), 4, 21);
  const Evaluation two = evaluate(env, pd(), 2, 21);
  REQUIRE(four.returns.size() == 4);
  CHECK(two.returns[0] == four.returns[0]);
  CHECK(two.returns[1] == four.returns[1]);
  CHECK(four.returns[0] != four.returns[1]);  // distinct goal directions per episode
  CHECK(evaluate(env, pd(), 2, 22).returns[0] != two.returns[0]);
}

TEST_CASE(
    "evaluate: the summary is the task's over the episodes, steps counted, standard error of the "
    "mean") {
  PointMassNavigation env;
  const Evaluation e = evaluate(env, pd(), 5, 3);
  CHECK(e.control_steps == 5 * 100);
  CHECK(e.summary.episodes == 5);
  double mean = 0;
  for (double r : e.returns) mean += r;
  mean /= 5;
  CHECK(e.summary.mean_return == Approx(mean));
  double ss = 0;
  for (double r : e.returns) ss += (r - mean) * (r - mean);
  CHECK(e.return_standard_error() == Approx(std::sqrt(ss / 4 / 5)));
  CHECK(e.summary["targets_reached"] > 5);
  CHECK(evaluate(env, pd(), 1, 3).return_standard_error() == 0.0);
}

TEST_CASE(
    "evaluate: zero actions earn nothing, seeded random actions repeat and do worse than a "
    "controller") {
  PointMassNavigation env;
  CHECK(evaluate(env, zero_actions(), 3, 1).summary.mean_return == Approx(0.0).margin(1e-12));
  const double r1 = evaluate(env, random_actions(2, 9), 3, 1).summary.mean_return;
  const double r2 = evaluate(env, random_actions(2, 9), 3, 1).summary.mean_return;
  CHECK(r1 == r2);
  CHECK(r1 < evaluate(env, pd(), 3, 1).summary.mean_return - 1.0);
}

TEST_CASE("evaluate: the observer sees each reset (step -1) and every step") {
  PointMassNavigation env;
  int resets = 0, steps = 0;
  evaluate(env, zero_actions(), 2, 1,
           [&](int, int step, const Environment&) { step < 0 ? ++resets : ++steps; });
  CHECK(resets == 2);
  CHECK(steps == 200);
}
