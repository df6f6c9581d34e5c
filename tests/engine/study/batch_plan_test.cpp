#include "engine/study/batch_plan.h"

#include <catch2/catch.hpp>

#include <filesystem>

#include "engine/parsing/sweep_reader.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

Sweep sweep(const std::string& extra = "",
            const std::string& methods = "\"trust_region\", \"bo\"") {
  return read_sweep_text(
      "[batch]\ncommand = \"design\"\nprojects = [\"../three_link_spin.toml\", "
      "\"../three_link_turning.toml\"]\nmethods = [" +
          methods + "]\nseeds = [1, 2]\n" + extra,
      (test::source_dir() / "projects" / "sweeps" / "plan.toml").string());
}

}  // namespace

TEST_CASE("batch plan: projects x methods x seeds, each in runs/<project>/<method>_s<seed>") {
  const std::vector<BatchRun> runs = plan_batch(sweep(), "/tmp/out");
  REQUIRE(runs.size() == 8);
  CHECK(runs[0].project_name == "three_link_spin");
  CHECK(runs[0].method == "trust_region");
  CHECK(runs[1].seed == 2);
  CHECK(runs[2].method == "bo");
  CHECK(runs[7].project_name == "three_link_turning");
  CHECK(runs[3].dir == "/tmp/out/runs/three_link_spin/bo_s2");
  CHECK(runs[3].log == "/tmp/out/runs/three_link_spin/bo_s2.log");
  CHECK(runs[3].input_project == runs[3].project);  // no project settings: the project itself
  CHECK(runs[0].arguments == std::vector<std::string>{"--workers 1"});
}

TEST_CASE("batch plan: overrides add options and project settings to the runs they select") {
  const std::vector<BatchRun> runs =
      plan_batch(sweep("[options]\nevaluations = 10\n[[override]]\nmethod = \"bo\"\noptions = { "
                       "batch = 4, workers = 2, evaluations = 6 }\n"
                       "[[override]]\nproject = \"../three_link_turning.toml\"\nset = { "
                       "\"simulation.duration\" = 2.0 }\n"),
                 "/tmp/out");
  CHECK(runs[0].arguments == std::vector<std::string>{"--evaluations 10", "--workers 1"});
  // The override's evaluations replace the sweep's in place: a command takes each option once.
  CHECK(runs[2].arguments ==
        std::vector<std::string>{"--evaluations 6", "--batch 4", "--workers 2"});
  CHECK(runs[0].set.empty());
  REQUIRE(runs[4].set.size() == 1);
  CHECK(runs[4].input_project == "/tmp/out/runs/three_link_turning/trust_region_s1.toml");
}

TEST_CASE("batch plan: an unknown design method or two projects of one name are user errors") {
  CHECK_THAT(test::error_of([] { plan_batch(sweep("", "\"trust_region\", \"bo_rl\""), "/tmp/o"); }),
             Catch::Contains("plan.toml:4: batch.methods: 'bo_rl' is not a design method"));
  const auto dir = test::temp_dir("batch_plan_stems");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  fs::copy_file(test::project_path("three_link_spin.toml"), dir / "a" / "robot.toml");
  fs::copy_file(test::project_path("three_link_spin.toml"), dir / "b" / "robot.toml");
  const Sweep two = read_sweep_text(
      "[batch]\ncommand = \"design\"\nprojects = [\"a/robot.toml\", \"b/robot.toml\"]\nmethods = "
      "[\"bo\"]\nseeds = [1]\n",
      (dir / "s.toml").string());
  CHECK_THAT(test::error_of([&] { plan_batch(two, "/tmp/o"); }),
             Catch::Contains("share the file name 'robot'"));
}

TEST_CASE(
    "batch plan: a run is pending, partial with a checkpoint, finished when run.json says so") {
  const auto out = test::temp_dir("batch_plan_state");
  const BatchRun r = plan_batch(sweep(), out.string())[0];
  CHECK(run_state(r) == RunState::pending);
  write_file_atomic(fs::path(r.dir) / "checkpoint.json", "{}");
  CHECK(run_state(r) == RunState::partial);
  write_file_atomic(fs::path(r.dir) / "run.json", "{\"finished\": false}");
  CHECK(run_state(r) == RunState::partial);
  write_file_atomic(fs::path(r.dir) / "run.json", "{\"finished\": true}");
  CHECK(run_state(r) == RunState::finished);
  const std::string line = run_command_line(sweep(), r, "/usr/bin/squama", true);
  CHECK_THAT(line, Catch::StartsWith("exec '/usr/bin/squama' design '"));
  CHECK_THAT(line, Catch::Contains("--method 'trust_region' --seed 1 --out '" + r.dir +
                                   "' --workers 1 --resume"));
  CHECK_THAT(line, Catch::EndsWith(">> '" + r.log + "' 2>&1"));
}

TEST_CASE(
    "batch plan: the shipped fig6 sweep gives every method the documented budget, each option "
    "once") {
  const Sweep s = read_sweep((test::project_path("sweeps") / "fig6.toml").string());
  const std::vector<BatchRun> runs = plan_batch(s, "/tmp/fig6");
  REQUIRE(runs.size() == 3 * 6 * 3);
  for (const BatchRun& r : runs) {
    INFO(r.project_name << " " << r.method);
    const bool own_controllers = r.method == "bo_rl" || r.method == "random_rl";
    CHECK(r.arguments == (own_controllers
                              ? std::vector<std::string>{"--designs 8", "--ppo-iterations 7",
                                                         "--warmup-iterations 4", "--workers 1"}
                              : std::vector<std::string>{"--designs 20", "--ppo-iterations 2",
                                                         "--warmup-iterations 20", "--workers 1"}));
    CHECK(r.set.size() == (r.method == "command" ? 1u : 0u));
  }
}
