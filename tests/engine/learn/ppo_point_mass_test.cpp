// PPO on the Simbody-free point-mass navigation task (task/point_mass_navigation.h).
//
// The bounds sit between PPO and what a weakened learner or a tuned hand
// controller scores, measured by the hidden "[.baseline]" case below
// (`build/tests/squama_engine_tests "[.baseline]"`, ~10 min):
//                 rise in 10 iterations     after 60 iterations (20 episodes, seed 99)
//                 seeds 3, 5, 6, 7          targets/episode   mean return
//   PPO           6.2 7.3 7.9 6.1           5.8-5.9           11.44-11.61
//   lr / 10       2.1 2.5 3.8 2.2           5.5-5.6           10.95-11.07
//   lr / 30       0.6 1.3 1.0 -             4.35-4.55          8.83-9.13
//   hand PD       -                         5.6               11.10 (best of a k x c grid: k 8, c 4)
// The success rate hardly separates them (0.85 PPO, 0.85 lr/10, 0.82 lr/30).
#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>

#include "engine/learn/train_run.h"
#include "engine/task/point_mass_navigation.h"

using namespace squama;

namespace {
std::unique_ptr<Environment> point_mass() {
  return std::make_unique<PointMassNavigation>();
}
// A proportional-derivative controller toward the goal: a = clamp(k (goal - x) - c v).
ActionRule hand_pd(double k, double c) {
  return [k, c](const double* o, double* a) {
    for (int i = 0; i < 2; ++i) a[i] = std::clamp(k * o[i] - c * o[2 + i], -1.0, 1.0);
  };
}
TrainRunResult solve(std::uint64_t seed, double learning_rate_divisor = 1.0) {
  PpoConfig cfg;
  cfg.seed = seed;
  cfg.learning_rate /= learning_rate_divisor;
  cfg.total_steps = 60 * cfg.batch();  // ~123k steps, seconds of CPU
  TrainRunOptions opt;
  opt.workers = 2;
  opt.eval_episodes = 20;
  opt.eval_seed = 99;
  return train_run(cfg, point_mass, opt);
}
double rise_in_10(std::uint64_t seed, double learning_rate_divisor = 1.0) {
  PpoConfig cfg;
  cfg.seed = seed;
  cfg.learning_rate /= learning_rate_divisor;
  cfg.total_steps = 10 * cfg.batch();
  TrainRunResult r = train_run(cfg, point_mass, TrainRunOptions{});
  return r.curves.back().mean_return - r.curves.front().mean_return;
}
}  // namespace

TEST_CASE("ppo: mean return rises by more than 5 within 10 iterations on the point mass (lr / 10 rises 2-4)") {
  const double rise = rise_in_10(3);
  INFO("mean return rose by " << rise);
  CHECK(rise > 5.0);  // measured 6.2; a learning rate 10x too small: 2.1
}

TEST_CASE("ppo: solves point-mass navigation better than a tuned hand controller and a 10x smaller learning rate") {
  TrainRunResult r = solve(5);
  PointMassNavigation env;
  Evaluation zero = evaluate(env, zero_actions(), 20, 99);
  Evaluation random = evaluate(env, random_actions(2, 1), 20, 99);
  Evaluation hand = evaluate(env, hand_pd(8.0, 4.0), 20, 99);
  INFO("trained " << r.eval.summary["targets_per_episode"] << " targets/episode, return " << r.eval.summary.mean_return
                  << ", success " << r.eval.summary["success_rate"] << "; hand PD "
                  << hand.summary["targets_per_episode"] << ", return " << hand.summary.mean_return << "; random "
                  << random.summary["targets_per_episode"] << "; zero " << zero.summary["targets_per_episode"]);
  CHECK(r.eval.summary.mean_return > hand.summary.mean_return);  // 11.46 against 11.10
  CHECK(r.eval.summary.mean_return > 11.25);                     // lr / 10: at most 11.07
  CHECK(r.eval.summary["targets_per_episode"] >= 5.7);           // lr / 10 and the hand PD: at most 5.6
  CHECK(r.eval.summary["success_rate"] >= 0.83);                 // lr / 30: at most 0.82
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

// The measurements behind the bounds above (hidden: minutes; prints a table).
TEST_CASE("ppo baselines: weakened learners and a hand controller grid", "[.baseline]") {
  for (double div : {1.0, 10.0, 30.0})
    for (std::uint64_t seed : {3u, 5u, 6u, 7u}) {
      const double rise = rise_in_10(seed, div);
      const TrainRunResult r = solve(seed, div);
      std::cout << "lr / " << div << "  seed " << seed << "  rise in 10: " << rise
                << "  targets/episode: " << r.eval.summary["targets_per_episode"]
                << "  return: " << r.eval.summary.mean_return << "  success: " << r.eval.summary["success_rate"] << "\n";
    }
  PointMassNavigation env;
  for (double k : {2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 16.0})
    for (double c : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) {
      const Evaluation e = evaluate(env, hand_pd(k, c), 20, 99);
      std::cout << "hand PD k " << k << " c " << c << "  targets/episode: " << e.summary["targets_per_episode"]
                << "  return: " << e.summary.mean_return << "\n";
    }
}
