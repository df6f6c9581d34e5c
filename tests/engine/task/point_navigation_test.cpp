#include <catch2/catch.hpp>

#include <cmath>

#include "engine/task/observation_layout.h"
#include "engine/io/data_dir.h"
#include "engine/learn/ppo_update.h"
#include "engine/problem/navigation_problem.h"
#include "test_paths.h"

using namespace squama;

namespace {
NavigationProblem nav() {
  static ScaleLibrary scales = ScaleLibrary::load(default_scales_dir());
  return load_navigation_problem(test::project_path("three_link_nav.toml").string(), "", scales);
}
}  // namespace

TEST_CASE(
    "point navigation: observation follows the deploy layout with the target one body length "
    "away") {
  NavigationProblem p = nav();
  auto env = p.make_env();
  REQUIRE(env->observation_size() == observation_size(p.project));
  Rng rng(1);
  env->reset(rng);
  std::vector<double> obs(env->observation_size());
  env->observe(obs.data());
  CHECK(obs[0] == Approx(1.0));  // cos 0, the design
  CHECK(obs[8] == 0.0);          // joint rates are 0 after reset
  CHECK(obs[9] == 0.0);
  CHECK(std::hypot(obs[10], obs[11]) == Approx(0.3));
  const double zero[2] = {0.0, 0.0};
  StepResult r = env->step(zero, rng);
  CHECK_FALSE(r.done());
  CHECK(std::abs(r.reward) < 0.05);  // holding still makes no progress
}

TEST_CASE("point navigation: the reward sums to progress in body lengths plus arrival bonuses") {
  NavigationProblem p = nav();
  auto env = p.make_env();
  auto& pn = static_cast<PointNavigation&>(*env);
  Rng rng(2);
  env->reset(rng);
  const double start = norm(pn.target() - pn.head());
  double total = 0;
  const double a[2] = {1.0, -1.0}, b[2] = {-1.0, 1.0};
  for (int k = 0; k < 8; ++k) total += env->step(k % 2 ? a : b, rng).reward;
  const double now = norm(pn.target() - pn.head());
  REQUIRE(env->metrics().sums.at(0) == 0);  // no arrival: the sum is the progress alone
  CHECK(total == Approx((start - now) / 0.3).margin(1e-9));
  CHECK(env->metrics().seconds == Approx(4.0));

  // A target placed inside the arrival radius is reached at the first step:
  // that step earns its progress plus the +1 arrival bonus, and a new target appears.
  NavigationProblem q = nav();
  q.project.task.target_distance = 0.01;  // arrival radius 0.05
  auto near_env = q.make_env();
  auto& near = static_cast<PointNavigation&>(*near_env);
  Rng rng2(4);
  near_env->reset(rng2);
  const Vec2 old_target = near.target();
  const double zero[2] = {0.0, 0.0};
  const double reward = near_env->step(zero, rng2).reward;
  CHECK(near_env->metrics().sums.at(0) == 1);
  CHECK(reward == Approx((0.01 - norm(old_target - near.head())) / 0.3 + 1.0).margin(1e-9));
  CHECK(norm(near.target() - old_target) > 1e-6);
}

TEST_CASE(
    "rollout: same seed gives the same buffer bits with 1 and 2 workers on the Simbody robot") {
  NavigationProblem p = nav();
  PpoConfig cfg;
  cfg.envs = 4;
  auto run = [&](int workers) {
    std::vector<EnvSlot> slots = make_env_slots(cfg.envs, 5, [&] { return p.make_env(); });
    PpoState st =
        make_ppo_state(cfg, slots[0].env->observation_size(), slots[0].env->action_size());
    RolloutBuffer buf;
    collect_rollout(slots, st.ac, st.obs_norm, st.rewards, {6, workers, cfg.gamma}, buf);
    return buf;
  };
  RolloutBuffer a = run(1), b = run(2);
  CHECK(a.raw_obs == b.raw_obs);
  CHECK(a.reward == b.reward);
  CHECK(a.actions == b.actions);
}

TEST_CASE("point navigation: line targets sit at successive body lengths along the start heading") {
  static ScaleLibrary scales = ScaleLibrary::load(default_scales_dir());
  NavigationProblem p =
      load_navigation_problem(test::project_path("three_link_track.toml").string(), "", scales);
  REQUIRE(p.project.task.targets == TargetPattern::line);
  {
    auto env = p.make_env();
    auto& pn = static_cast<PointNavigation&>(*env);
    Rng rng(3), other(99);
    env->reset(rng);
    const Vec2 start = pn.head();
    CHECK(pn.target().x == Approx(start.x + 0.3));  // heading 0: straight ahead along +x
    CHECK(pn.target().y == Approx(start.y).margin(1e-12));
    env->reset(other);  // the line does not depend on the random stream
    CHECK(pn.target().x == Approx(start.x + 0.3));
  }
  // Targets 1 cm apart, inside the 5 cm arrival radius of a robot that holds
  // still: each step reaches one and the next appears 1 cm further on, until
  // one lies outside the radius.
  p.project.task.target_distance = 0.01;
  p.project.task.line_angle = M_PI / 2;
  NavigationProblem q = navigation_problem(p.project, scales);
  auto env = q.make_env();
  auto& pn = static_cast<PointNavigation&>(*env);
  Rng rng(4);
  env->reset(rng);
  const Vec2 start = pn.head();
  const double zero[2] = {0.0, 0.0};
  for (int k = 1; k <= 6; ++k) {
    env->step(zero, rng);
    const int reached = std::min(k, 4);
    CHECK(pn.nav_metrics().targets_reached == reached);
    CHECK(pn.target().x == Approx(start.x).margin(1e-9));  // turned 90 deg: along +y
    CHECK(pn.target().y == Approx(start.y + 0.01 * (reached + 1)));
  }
}
