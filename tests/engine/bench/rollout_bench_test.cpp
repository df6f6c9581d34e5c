// Speed is measured by `squama bench rollout`, never asserted here: this checks
// what the benchmark counts and reports.
#include "engine/bench/rollout_bench.h"

#include <catch2/catch.hpp>

#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("rollout bench: one result per worker count, counting every environment's steps") {
  const std::vector<RolloutBenchResult> r = bench_rollout(
      test::data_path("projects/tiny_nav.toml").string(), {1, 2}, 2, 1, test::shipped_scales());
  REQUIRE(r.size() == 2);
  CHECK(r[0].workers == 1);
  CHECK(r[1].workers == 2);
  for (const RolloutBenchResult& x : r) {
    CHECK(x.control_steps == 8 * 2);  // 8 environments x 2 steps
    CHECK(x.control_steps_per_s > 0.0);
    CHECK(x.sim_steps_per_s / x.control_steps_per_s ==
          Approx(20.0));  // tiny_nav: 5 ms steps, 10 Hz control
  }
  // Beside the speed: the scheme, and a reward the worker count does not change.
  CHECK(r[0].time_step == 0.005);
  CHECK(r[0].integrator == "implicit_euler");
  CHECK(r[0].mean_reward != 0.0);
  CHECK(r[1].mean_reward == r[0].mean_reward);
  const nlohmann::json j = rollout_bench_json(r);
  REQUIRE(j["results"].size() == 2);
  CHECK(j["results"][1]["mean_reward"] == r[1].mean_reward);
  CHECK(j["results"][1]["workers"] == 2);
  CHECK(j["results"][0]["control_steps"] == 16);
}

TEST_CASE("rollout bench: a project without point navigation is a user error naming it") {
  CHECK_THAT(test::error_of([] {
               bench_rollout(test::project_path("three_link_spin.toml").string(), {1}, 1, 1,
                             test::shipped_scales());
             }),
             Catch::Contains("three_link_spin.toml"));
}
