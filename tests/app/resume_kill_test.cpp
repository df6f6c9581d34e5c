// A design or co-design run killed (SIGKILL) at a random point resumes with
// --resume to exactly the uninterrupted run: the same history (wall-clock
// column aside), best design and policy, byte for byte; and the worker count
// does not change the result.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <sstream>

#include "engine/util/atomic_file.h"
#include "test_paths.h"

using squama::test::run_command;
using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

namespace {

// design_history.csv without its wall_seconds column (the last one).
std::string without_wall(const fs::path& csv) {
  std::istringstream in(squama::read_file(csv));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// Runs `args` killed after `seconds`, then resumes until it finishes.
// Returns the rows the killed run had recorded.
long kill_then_resume(const std::string& args, const fs::path& out, double seconds) {
  run_command("timeout --signal=KILL " + std::to_string(seconds) + " " +
              shell_arg(squama::test::squama_binary()) + " " + args + " >/dev/null 2>&1");
  const bool started = fs::exists(out / "checkpoint.json");
  long rows = 0;
  if (started) {
    const std::string h = squama::read_file(out / "design_history.csv");
    rows = static_cast<long>(std::count(h.begin(), h.end(), '\n')) - 1;
  }
  auto r = run_squama(args + (started ? " --resume" : ""));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  return rows;
}

template <class F>
double timed(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE(
    "resume: a design search killed at random points resumes to the uninterrupted run, byte for "
    "byte") {
  const std::string spin = shell_arg(squama::test::project_path("three_link_spin.toml"));
  const fs::path whole = squama::test::temp_dir("resume_design_whole");
  const std::string opts = " --method trust_region --evaluations 14 --seed 5 --workers 2 --out ";
  const double wall = timed(
      [&] { REQUIRE(run_squama("design " + spin + opts + shell_arg(whole)).exit_code == 0); });
  const fs::path one = squama::test::temp_dir("resume_design_one_worker");
  REQUIRE(run_squama("design " + spin +
                     " --method trust_region --evaluations 14 --seed 5 --workers 1 --out " +
                     shell_arg(one))
              .exit_code == 0);
  CHECK(without_wall(one / "design_history.csv") == without_wall(whole / "design_history.csv"));
  std::mt19937 rng(11);
  int interrupted = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const fs::path part = squama::test::temp_dir("resume_design_kill" + std::to_string(trial));
    const double at =
        std::uniform_real_distribution<double>(0.2, 0.8)(rng) * wall;  // kill times within the run
    INFO("trial " << trial << ": killed after " << at << " s");
    const long rows = kill_then_resume("design " + spin + opts + shell_arg(part), part, at);
    interrupted += rows > 0 && rows < 14;
    CHECK(without_wall(part / "design_history.csv") == without_wall(whole / "design_history.csv"));
    CHECK(squama::read_file(part / "best_design.json") ==
          squama::read_file(whole / "best_design.json"));
  }
  CHECK(interrupted >= 1);  // at least one kill landed mid-search
}

TEST_CASE(
    "resume: a co-design run killed at random points resumes to the uninterrupted run, byte for "
    "byte") {
  const std::string nav = shell_arg(squama::test::data_path("projects/tiny_nav.toml"));
  const std::string opts =
      " --method trust_region --designs 5 --ppo-iterations 1 --eval-episodes 2 --seed 3 --out ";
  const fs::path whole = squama::test::temp_dir("resume_codesign_whole");
  const double wall = timed([&] {
    REQUIRE(run_squama("codesign " + nav + opts + shell_arg(whole) + " --workers 2").exit_code ==
            0);
  });
  const fs::path one = squama::test::temp_dir("resume_codesign_one_worker");
  REQUIRE(run_squama("codesign " + nav + opts + shell_arg(one) + " --workers 1").exit_code == 0);
  CHECK(without_wall(one / "design_history.csv") == without_wall(whole / "design_history.csv"));
  CHECK(squama::read_file(one / "policy.json") == squama::read_file(whole / "policy.json"));
  std::mt19937 rng(12);
  int interrupted = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const fs::path part = squama::test::temp_dir("resume_codesign_kill" + std::to_string(trial));
    const double at = std::uniform_real_distribution<double>(0.2, 0.8)(rng) * wall;
    INFO("trial " << trial << ": killed after " << at << " s");
    const long rows =
        kill_then_resume("codesign " + nav + opts + shell_arg(part) + " --workers 2", part, at);
    interrupted += rows > 0 && rows < 5;
    CHECK(without_wall(part / "design_history.csv") == without_wall(whole / "design_history.csv"));
    for (const char* f : {"best_design.json", "policy.json", "final_policy.json"})
      CHECK(squama::read_file(part / f) == squama::read_file(whole / f));
  }
  CHECK(interrupted >= 1);  // at least one kill landed mid-run
}
