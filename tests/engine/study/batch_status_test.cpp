#include "engine/study/batch_status.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "engine/parsing/sweep_reader.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

// The record a batch keeps: project paths relative to the original sweep
// file's folder, which do not resolve from the batch folder.
const char* kRecord =
    "[batch]\nname = \"study\"\ncommand = \"codesign\"\nprojects = [\"../robot_i_nav.toml\", "
    "\"../robot_s_nav.toml\"]\nmethods = [\"trust_region\", \"fixed_rl\"]\nseeds = [1, 2]\n";

}  // namespace

TEST_CASE(
    "batch status: every planned run with its state and metric, read from the batch folder alone") {
  const fs::path out = test::temp_dir("batch_status");
  write_file_atomic(out / "sweep.toml", kRecord);
  REQUIRE(is_batch_folder(out));
  const fs::path i_runs = out / "runs" / "robot_i_nav";
  write_file_atomic(i_runs / "trust_region_s1" / "run.json",
                    "{\"finished\": true, \"control_steps\": 6144, \"wall_seconds\": 90.0}");
  write_file_atomic(i_runs / "trust_region_s1" / "eval.json", "{\"speed_m_s\": 0.125}");
  write_file_atomic(i_runs / "trust_region_s2" / "checkpoint.json", "{}");
  write_file_atomic(i_runs / "trust_region_s2" / "run.json",
                    "{\"finished\": false, \"wall_seconds\": 30.0}");

  const BatchStatus s = read_batch_status(out);
  CHECK(s.name == "study");
  CHECK(s.metric == "speed_m_s");
  REQUIRE(s.runs.size() == 8);  // 2 projects x 2 methods x 2 seeds
  CHECK(s.count(RunState::finished) == 1);
  CHECK(s.count(RunState::partial) == 1);
  CHECK(s.count(RunState::pending) == 6);
  const BatchRunStatus& done = s.runs[0];
  CHECK(done.project_name == "robot_i_nav");
  CHECK(done.method == "trust_region");
  CHECK(done.seed == 1);
  CHECK(done.state == RunState::finished);
  CHECK(done.metric == 0.125);
  CHECK(done.wall_seconds == 90.0);
  CHECK(done.control_steps == 6144);
  CHECK(fs::path(done.dir) == i_runs / "trust_region_s1");
  CHECK(s.runs[1].state == RunState::partial);
  CHECK(std::isnan(s.runs[1].metric));
  CHECK(s.runs[7].project_name == "robot_s_nav");
  CHECK(s.runs[7].method == "fixed_rl");
  CHECK(s.runs[7].seed == 2);
}

TEST_CASE(
    "batch status: a folder without a batch, or with a broken record, is a user error naming it") {
  const fs::path out = test::temp_dir("batch_status_errors");
  fs::create_directories(out);
  CHECK_FALSE(is_batch_folder(out));
  CHECK_THROWS_WITH(read_batch_status(out), Catch::Contains(out.string() + ": holds no batch"));
  write_file_atomic(out / "sweep.toml",
                    "[batch]\nprojects = [\"a.toml\"]\nmethods = [\"trust_region\"]\nseeds = "
                    "[1]\nmetrik = \"speed_m_s\"\n");
  CHECK_THROWS_WITH(read_batch_status(out),
                    Catch::Contains("sweep.toml:5") && Catch::Contains("metrik"));
}

TEST_CASE("sweep record: read without its project files, which a fresh sweep must have") {
  const fs::path out = test::temp_dir("sweep_record");
  write_file_atomic(out / "sweep.toml", kRecord);
  CHECK_THROWS_WITH(read_sweep((out / "sweep.toml").string()), Catch::Contains("no project file"));
  const Sweep s = read_sweep_record((out / "sweep.toml").string());
  REQUIRE(s.projects.size() == 2);
  CHECK(fs::path(s.projects[1]).stem() == "robot_s_nav");
  CHECK(s.seeds == std::vector<std::uint64_t>{1, 2});
}
