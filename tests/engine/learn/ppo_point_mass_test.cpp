// PPO on the Simbody-free point-mass navigation task (task/point_mass_navigation.h).
#include <catch2/catch.hpp>

#include "engine/learn/train_run.h"
#include "engine/task/point_mass_navigation.h"

using namespace squama;

namespace {
std::unique_ptr<Environment> point_mass() {
  return std::make_unique<PointMassNavigation>();
}
}  // namespace

TEST_CASE("ppo: mean return rises by at least 1 within 10 iterations on the point mass") {
  PpoConfig cfg;
  cfg.seed = 3;
  cfg.total_steps = 10 * cfg.batch();
  TrainRunResult r = train_run(cfg, point_mass, TrainRunOptions{});
  REQUIRE(r.curves.size() == 10);
  const double first = r.curves.front().mean_return;
  const double last = r.curves.back().mean_return;
  INFO("mean return " << first << " -> " << last);
  CHECK(last > first + 1.0);
}

TEST_CASE("ppo: solves point-mass navigation - 3+ targets per 10 s episode at 75%+ success") {
  PpoConfig cfg;
  cfg.seed = 5;
  cfg.total_steps = 60 * cfg.batch();  // ~123k steps, seconds of CPU
  TrainRunOptions opt;
  opt.workers = 2;
  opt.eval_episodes = 20;
  opt.eval_seed = 99;
  TrainRunResult r = train_run(cfg, point_mass, opt);
  PointMassNavigation env;
  Evaluation zero = evaluate(env, zero_actions(), 20, 99);
  Evaluation random = evaluate(env, random_actions(2, 1), 20, 99);
  INFO("trained " << r.eval.summary["targets_per_episode"] << " targets/episode, success "
                  << r.eval.summary["success_rate"] << "; random "
                  << random.summary["targets_per_episode"] << "; zero "
                  << zero.summary["targets_per_episode"]);
  CHECK(r.eval.summary["targets_per_episode"] >= 3.0);
  CHECK(r.eval.summary["success_rate"] >= 0.75);
  CHECK(zero.summary["targets_reached"] == 0);
  CHECK(random.summary["targets_per_episode"] < 0.5);
}

TEST_CASE("ppo: same seed gives the same parameters bit for bit with 1 or 2 workers") {
  PpoConfig cfg;
  cfg.seed = 8;
  cfg.total_steps = 3 * cfg.batch();
  TrainRunOptions one, two;
  two.workers = 2;
  TrainRunResult a = train_run(cfg, point_mass, one);
  TrainRunResult b = train_run(cfg, point_mass, two);
  CHECK(a.state.ac.params == b.state.ac.params);
  CHECK(a.state.obs_norm.stats.mean == b.state.obs_norm.stats.mean);
  cfg.seed = 9;
  TrainRunResult c = train_run(cfg, point_mass, one);
  CHECK(a.state.ac.params != c.state.ac.params);
}
