#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "engine/learn/train_run.h"
#include "engine/task/point_mass_navigation.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;

namespace {
std::unique_ptr<Environment> point_mass() {
  return std::make_unique<PointMassNavigation>();
}
}  // namespace

TEST_CASE(
    "train run: stop after 2 iterations then resume equals an uninterrupted run bit for bit") {
  PpoConfig cfg;
  cfg.seed = 21;
  cfg.total_steps = 4 * cfg.batch();
  TrainRunOptions straight;
  straight.out_dir = test::temp_dir("resume_straight").string();
  straight.eval_episodes = 2;
  TrainRunResult a = train_run(cfg, point_mass, straight);

  TrainRunOptions cut = straight;
  cut.out_dir = test::temp_dir("resume_cut").string();
  cut.stop_after = 2;
  TrainRunResult first = train_run(cfg, point_mass, cut);
  CHECK_FALSE(first.finished);
  CHECK(first.state.iteration == 2);
  cut.stop_after = 0;
  cut.resume = true;
  TrainRunResult b = train_run(cfg, point_mass, cut);
  REQUIRE(b.finished);
  CHECK(b.state.iteration == 4);
  CHECK(b.curves.size() == 4);
  CHECK(a.state.ac.params == b.state.ac.params);
  CHECK(a.state.adam.v == b.state.adam.v);
  CHECK(a.eval.summary.mean_return == b.eval.summary.mean_return);
  CHECK(read_file(std::filesystem::path(straight.out_dir) / "policy.json") ==
        read_file(std::filesystem::path(cut.out_dir) / "policy.json"));
}

TEST_CASE(
    "train run: the run folder holds the curve, the policy, the checkpoint and the final "
    "evaluation") {
  PpoConfig cfg;
  cfg.seed = 4;
  cfg.envs = 2;
  cfg.steps_per_env = 64;
  cfg.minibatches = 4;
  cfg.total_steps = 3 * cfg.batch();
  TrainRunOptions opt;
  opt.out_dir = test::temp_dir("train_run_files").string();
  opt.eval_episodes = 3;
  std::vector<std::string> progress;
  opt.progress = [&](const std::string& line) { progress.push_back(line); };
  const TrainRunResult r = train_run(cfg, point_mass, opt);
  REQUIRE(r.finished);
  const std::filesystem::path dir = opt.out_dir;
  for (const char* f : {"curves.csv", "policy.json", "checkpoint.json", "eval.json"})
    CHECK(std::filesystem::exists(dir / f));
  const std::string curves = read_file(dir / "curves.csv");
  CHECK(std::count(curves.begin(), curves.end(), '\n') ==
        1 + 3);  // header and one row per iteration
  CHECK(progress.size() >= 3);
  CHECK(r.eval.summary.episodes == 3);
  CHECK(r.state.control_steps == 3 * cfg.batch());
}
