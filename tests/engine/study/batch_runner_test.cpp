// The runner against a stand-in for squama: a shell script that records how
// it was called, writes a finished run folder, and fails for seed 3.
#include "engine/study/batch_runner.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <mutex>

#include "engine/parsing/sweep_reader.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

// `fake design PROJECT --method M --seed S --out DIR ...`
const char* kFake = R"(#!/bin/sh
out=""; seed=""; prev=""
for a in "$@"; do
  [ "$prev" = "--out" ] && out="$a"
  [ "$prev" = "--seed" ] && seed="$a"
  prev="$a"
done
echo "$@" >> "$(dirname "$0")/calls.txt"
[ -n "$SQUAMA_SINGLE_PROCESS" ] && echo "$seed" >> "$(dirname "$0")/single_process.txt"
[ "$seed" = "3" ] && { echo "seed 3 fails" >&2; exit 3; }
mkdir -p "$out"
echo '{"score": 1.5}' > "$out/best_design.json"
printf 'control_steps,best_score\n10,1.0\n20,1.5\n' > "$out/design_history.csv"
echo '{"finished": true, "control_steps": 20}' > "$out/run.json"
)";

struct Setup {
  fs::path dir = test::temp_dir("batch_runner");
  fs::path fake = dir / "fake_squama";
  Sweep sweep = read_sweep_text(
      "[batch]\ncommand = \"design\"\nprojects = [\"../three_link_spin.toml\"]\nmethods = [\"bo\", "
      "\"random\"]\n"
      "seeds = [1, 2, 3]\n",
      (test::source_dir() / "projects" / "sweeps" / "runner.toml").string());
  std::vector<BatchRun> runs = plan_batch(sweep, (dir / "out").string());
  Setup() {
    write_file_atomic(fake, kFake);
    fs::permissions(fake, fs::perms::owner_all);
  }
  int calls() const {
    std::error_code ec;
    if (!fs::exists(dir / "calls.txt", ec)) return 0;
    const std::string c = read_file(dir / "calls.txt");
    return static_cast<int>(std::count(c.begin(), c.end(), '\n'));
  }
};

}  // namespace

TEST_CASE(
    "batch runner: every run once, two at a time, a failed run is reported and does not stop the "
    "rest") {
  Setup s;
  std::vector<std::string> lines;
  std::mutex mu;
  BatchOptions o{s.fake.string(), 2, [&](const std::string& l) {
                   std::lock_guard<std::mutex> lock(mu);
                   lines.push_back(l);
                 }};
  // The interim-summary hook: once per run that finished, each time with at
  // least that many on disk (the other job's run may have just finished too).
  int finished_calls = 0;
  bool counts_agree = true;
  o.run_finished = [&] {
    ++finished_calls;
    int on_disk = 0;
    for (const BatchRun& r : s.runs) on_disk += run_state(r) == RunState::finished;
    counts_agree = counts_agree && on_disk >= finished_calls;
  };
  const std::vector<RunOutcome> out = run_batch(s.sweep, s.runs, o);
  CHECK(finished_calls == 4);
  CHECK(counts_agree);
  REQUIRE(out.size() == 6);
  CHECK(s.calls() == 6);
  CHECK_FALSE(fs::exists(s.dir / "single_process.txt"));  // one process: nothing to tell
  for (size_t i = 0; i < 6; ++i) {
    INFO(s.runs[i].method << " seed " << s.runs[i].seed);
    CHECK(out[i].exit_code == (s.runs[i].seed == 3 ? 3 : 0));
    CHECK(run_state(s.runs[i]) == (s.runs[i].seed == 3 ? RunState::pending : RunState::finished));
  }
  CHECK_THAT(read_file(s.runs[2].log), Catch::Contains("seed 3 fails"));
  CHECK_THAT(lines.back(), Catch::StartsWith("batch runner: 6/6 done, 0 running, 0 left"));
  bool failed_line = false;
  for (const std::string& l : lines)
    failed_line = failed_line || l.find("FAILED three_link_spin bo seed 3") != std::string::npos;
  CHECK(failed_line);

  // Again: the four finished runs are skipped, only the failed ones run.
  const std::vector<RunOutcome> again = run_batch(s.sweep, s.runs, o);
  CHECK(s.calls() == 6 + 2);
  CHECK(again[0].before == RunState::finished);
}

TEST_CASE("batch runner: a partial run resumes with --resume, a pending one starts clean") {
  Setup s;
  write_file_atomic(fs::path(s.runs[0].dir) / "checkpoint.json", "{}");
  write_file_atomic(fs::path(s.runs[1].dir) / "stale.txt", "from a run that never checkpointed");
  run_batch(s.sweep, s.runs, {s.fake.string(), 1, nullptr});
  const std::string calls = read_file(s.dir / "calls.txt");
  CHECK_THAT(calls, Catch::Contains("--seed 1 --out " + s.runs[0].dir + " --workers 1 --resume"));
  CHECK_THAT(calls, Catch::Contains("--seed 2 --out " + s.runs[1].dir + " --workers 1\n"));
  CHECK_FALSE(fs::exists(fs::path(s.runs[1].dir) / "stale.txt"));
}

TEST_CASE("batch runner: the progress line counts runs and estimates from finished ones") {
  CHECK(batch_progress_line(0, 2, 10, 2, 0.0) == "0/12 done, 2 running, 10 left");
  CHECK(batch_progress_line(4, 2, 6, 2, 30.0) == "4/12 done, 2 running, 6 left; ETA 2 min");
  CHECK(batch_progress_line(10, 1, 0, 2, 20.0) == "10/11 done, 1 running, 0 left; ETA 20 s");
  CHECK(batch_progress_line(11, 0, 0, 2, 20.0) == "11/11 done, 0 running, 0 left");
}

TEST_CASE("batch runner: as rank 1 of 2 it runs runs 1, 3, 5 only, and tells their children to stay one process") {
  Setup s;
  BatchOptions o{s.fake.string(), 1, nullptr, 1, 2};
  const std::vector<RunOutcome> out = run_batch(s.sweep, s.runs, o);
  REQUIRE(out.size() == 6);
  CHECK(s.calls() == 3);
  const std::string calls = read_file(s.dir / "calls.txt");
  for (size_t i = 0; i < 6; ++i) {
    INFO("run " << i);
    CHECK((calls.find("--out " + s.runs[i].dir + " ") != std::string::npos) == (i % 2 == 1));
  }
  CHECK(read_file(s.dir / "single_process.txt").size() == 6);  // three lines "<seed>\n"
}
