// Speed is measured by `squama bench train`, never asserted here: this checks
// what the benchmark counts and reports. The same iterations give the same
// return for every worker count (rollouts are deterministic per seed).
#include "engine/bench/train_bench.h"

#include <catch2/catch.hpp>

#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE(
    "train bench: full iterations of 2048 steps, time split into rollout and update, same learning "
    "for any worker count") {
  const std::vector<TrainBenchResult> r = bench_train(
      test::data_path("projects/tiny_nav.toml").string(), {1, 2}, 2, test::shipped_scales());
  REQUIRE(r.size() == 2);
  for (const TrainBenchResult& x : r) {
    CHECK(x.iterations == 2);
    CHECK(x.control_steps == 2 * 2048);
    CHECK(x.rollout_seconds > 0.0);
    CHECK(x.update_seconds > 0.0);
    CHECK(x.rollout_seconds + x.update_seconds <= x.seconds * 1.0001);
  }
  CHECK(r[0].last_mean_return == r[1].last_mean_return);
  const nlohmann::json j = train_bench_json(r);
  REQUIRE(j["results"].size() == 2);
  CHECK(j["results"][1]["workers"] == 2);
  CHECK(j["results"][0]["control_steps"] == 4096);
  CHECK(j["results"][0]["update_fraction"].get<double>() > 0.0);
  CHECK(j["results"][0]["update_fraction"].get<double>() < 1.0);
}
