#include "engine/learn/checkpoint.h"

#include <catch2/catch.hpp>

#include "engine/io/csv_table.h"
#include "engine/io/json_reader.h"
#include "engine/learn/ppo_update.h"
#include "engine/learn/rollout.h"
#include "engine/task/point_mass_navigation.h"
#include "test_paths.h"

using namespace squama;

namespace {

PpoConfig config() {
  PpoConfig cfg;
  cfg.seed = 8;
  cfg.envs = 2;
  cfg.steps_per_env = 32;
  cfg.minibatches = 2;
  cfg.total_steps = 4 * cfg.batch();
  cfg.hidden = {8};
  return cfg;
}

std::vector<EnvSlot> slots(const PpoConfig& cfg) {
  return make_env_slots(cfg.envs, cfg.seed, [] { return std::make_unique<PointMassNavigation>(); });
}

}  // namespace

TEST_CASE("checkpoint: a restored checkpoint continues exactly where the run stood") {
  const PpoConfig cfg = config();
  PpoState state = make_ppo_state(cfg, 4, 2);
  std::vector<EnvSlot> env = slots(cfg);
  std::vector<CurveRow> curves;
  PpoScratch scratch;
  for (int i = 0; i < 2; ++i) {
    const IterationStats st = ppo_iteration(state, env, cfg, 1, scratch);
    curves.push_back({state.iteration,
                      state.control_steps,
                      st.summary.mean_return,
                      {{"success_rate", 0.5}},
                      3,
                      1.0});
  }
  const nlohmann::json doc =
      nlohmann::json::parse(checkpoint_json(cfg, state, env, curves, 12.5).dump());

  PpoState back = make_ppo_state(cfg, 4, 2);
  std::vector<EnvSlot> env_back = slots(cfg);
  std::vector<CurveRow> curves_back;
  double wall = 0;
  restore_checkpoint(JsonReader("checkpoint.json", doc), cfg, back, env_back, curves_back, wall);
  CHECK(back.iteration == 2);
  CHECK(back.control_steps == state.control_steps);
  CHECK(back.ac.params == state.ac.params);
  CHECK(back.adam.m == state.adam.m);
  CHECK(back.adam.t == state.adam.t);
  CHECK(back.obs_norm.stats.mean == state.obs_norm.stats.mean);
  CHECK(wall == 12.5);
  REQUIRE(curves_back.size() == 2);
  CHECK(curves_back[1].metrics[0].name == "success_rate");
  // The next iteration from the restored state equals the one from the original.
  PpoScratch scratch_back;
  ppo_iteration(state, env, cfg, 1, scratch);
  ppo_iteration(back, env_back, cfg, 1, scratch_back);
  CHECK(back.ac.params == state.ac.params);
}

TEST_CASE("checkpoint: one from another configuration is refused naming the field") {
  const PpoConfig cfg = config();
  PpoState state = make_ppo_state(cfg, 4, 2);
  std::vector<EnvSlot> env = slots(cfg);
  const nlohmann::json doc = checkpoint_json(cfg, state, env, {}, 0.0);
  PpoConfig other = cfg;
  other.seed = 9;
  std::vector<CurveRow> curves;
  double wall = 0;
  const std::string msg = test::error_of([&] {
    restore_checkpoint(JsonReader("run/checkpoint.json", doc), other, state, env, curves, wall);
  });
  CHECK_THAT(msg,
             Catch::StartsWith("run/checkpoint.json: config.seed: the checkpoint was made with 8"));
  nlohmann::json wrong = doc;
  wrong["format"] = "squama-checkpoint-1";
  CHECK_THAT(test::error_of([&] {
               restore_checkpoint(JsonReader("c.json", wrong), cfg, state, env, curves, wall);
             }),
             Catch::Contains("format: expected \"squama-checkpoint-2\""));
}

TEST_CASE("checkpoint: curves.csv has the run's columns around the task's metrics") {
  const std::vector<CurveRow> rows = {
      {1, 512, 0.25, {{"success_rate", 0.1}, {"speed_m_s", 0.02}}, 4, 1.5},
      {2, 1024, 0.5, {{"success_rate", 0.3}, {"speed_m_s", 0.04}}, 5, 3.0}};
  const CsvTable t = parse_csv(curves_csv(rows), "curves.csv");
  CHECK(t.columns == std::vector<std::string>{"iteration", "control_steps", "mean_return",
                                              "success_rate", "speed_m_s", "episodes",
                                              "wall_seconds"});
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[1][1] == 1024);
  CHECK(t.rows[1][4] == 0.04);
}
