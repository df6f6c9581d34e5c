#include "engine/task/point_mass_navigation.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace squama;

namespace {

// A PD controller on the goal offset, braking on the velocity (the environment clips to [-1, 1]).
void toward_goal(const double* obs, double* a) {
  a[0] = 3.0 * obs[0] - 2.0 * obs[2];
  a[1] = 3.0 * obs[1] - 2.0 * obs[3];
}

struct Episode {
  double reward = 0.0;
  int steps = 0;
  NavMetrics metrics;
};

Episode run(PointMassNavigation& env, std::uint64_t seed, bool push) {
  Rng rng(seed);
  env.reset(rng);
  Episode e;
  double obs[4], a[2] = {0.0, 0.0};
  for (;;) {
    env.observe(obs);
    if (push) toward_goal(obs, a);
    const StepResult r = env.step(a, rng);
    e.reward += r.reward;
    ++e.steps;
    if (r.done()) break;
  }
  e.metrics = env.nav_metrics();
  return e;
}

}  // namespace

TEST_CASE("point mass navigation: a goal 1 m away, at rest, doing nothing earns nothing for 10 s") {
  PointMassNavigation env;
  Rng rng(3);
  env.reset(rng);
  double obs[4];
  env.observe(obs);
  CHECK(std::hypot(obs[0], obs[1]) == Approx(1.0));
  CHECK(obs[2] == 0.0);
  CHECK(obs[3] == 0.0);
  const Episode idle = run(env, 3, false);
  CHECK(idle.steps == 100);
  CHECK(idle.reward == Approx(0.0).margin(1e-12));
  CHECK(idle.metrics.targets_reached == 0);
  CHECK(idle.metrics.seconds == Approx(10.0));
}

TEST_CASE(
    "point mass navigation: pushing at the goal reaches several, reward is progress plus 1 per "
    "arrival") {
  PointMassNavigation env;
  const Episode e = run(env, 5, true);
  CHECK(e.metrics.targets_reached >= 3);
  CHECK(e.metrics.completed_distance == Approx(e.metrics.targets_reached * 1.0));
  CHECK(e.metrics.completed_time <= e.metrics.seconds);
  // Each arrival: 1 m of progress minus the remaining < 0.1 m, plus the bonus.
  CHECK(e.reward > e.metrics.targets_reached * (1.0 + 0.9) - 1.0);
  CHECK(e.reward < e.metrics.targets_reached * 2.0 + 1.0);
}

TEST_CASE(
    "point mass navigation: the same seed gives the same episode, a larger gain gets there "
    "faster") {
  PointMassNavigation a, b;
  CHECK(run(a, 11, true).reward == run(b, 11, true).reward);
  PointMassNavigation weak(0.3), strong(3.0);
  CHECK(run(strong, 11, true).metrics.targets_reached >
        run(weak, 11, true).metrics.targets_reached);
}

TEST_CASE(
    "point mass navigation: with a design the gain follows it, without one set_design is refused") {
  PointMassNavigation plain;
  CHECK_FALSE(plain.set_design({0.0}));
  PointMassNavigation designed([](const std::vector<double>& d) { return d[0]; }, {0.2});
  const int slow = run(designed, 7, true).metrics.targets_reached;
  CHECK(designed.set_design({3.0}));
  CHECK(run(designed, 7, true).metrics.targets_reached > slow);
}
