// The BodyGen-style design stage: the first action of an episode sets the
// free links' orientations (start + pi a), the robot then runs the task on
// that design, and the design stage sees no target or state.
#include <catch2/catch.hpp>

#include "engine/task/design_stage.h"
#include "engine/problem/navigation_problem.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("design stage: the first action chooses the design, then the task runs on it") {
  const NavigationProblem nav =
      load_navigation_problem(test::project_path("three_link_nav.toml").string(), "", test::shipped_scales());
  const std::vector<double> start = {0.0, 0.0, 0.0};
  DesignStageEnvironment env(nav.make_env(), {0, 2}, start);  // the middle link stays put
  CHECK(env.observation_size() == 1 + 12);
  CHECK(env.design_inputs() == 1 + 6);
  CHECK(env.action_size() == 2);
  Rng rng(3);
  env.reset(rng);
  std::vector<double> obs(13);
  env.observe(obs.data());
  CHECK(obs[0] == 1.0);                                   // the design stage
  CHECK(obs[1] == 1.0);                                   // cos of the start design
  for (int i = 7; i < 13; ++i) CHECK(obs[static_cast<size_t>(i)] == 0.0);  // no joints, no target
  const double a[2] = {0.5, -0.25};
  const StepResult r = env.step(a, rng);
  CHECK(r.reward == 0.0);
  CHECK_FALSE(r.done());
  CHECK(env.design()[0] == Approx(kPi / 2));
  CHECK(env.design()[1] == 0.0);
  CHECK(env.design()[2] == Approx(wrap_two_pi(-kPi / 4)));
  env.observe(obs.data());
  CHECK(obs[0] == 0.0);
  CHECK(obs[1] == Approx(0.0).margin(1e-12));  // cos(pi/2): the task sees the chosen design
  CHECK(obs[4] == Approx(1.0));                // sin(pi/2)
  CHECK(obs[11] != 0.0);                       // and its target
  int steps = 1;
  while (!env.step(a, rng).done()) ++steps;
  CHECK(steps == 64);  // then a whole task episode
}
