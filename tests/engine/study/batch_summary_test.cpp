#include "engine/study/batch_summary.h"

#include <catch2/catch.hpp>

#include <filesystem>

#include <fmt/format.h>
#include "engine/io/csv_table.h"
#include "engine/parsing/sweep_reader.h"
#include "engine/util/atomic_file.h"

#include "engine/util/statistics.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

Sweep sweep() {
  return read_sweep_text(
      "[batch]\ncommand = \"codesign\"\nprojects = [\"../robot_i_nav.toml\"]\nmethods = "
      "[\"trust_region\", "
      "\"fixed_rl\"]\nseeds = [1, 2, 3]\nfraction_of_best = 0.5\n",
      (test::source_dir() / "projects" / "sweeps" / "summary.toml").string());
}

// A finished co-design run folder: eval.json's speed and a 3-round history.
void fake_run(const BatchRun& r, double speed, const std::vector<double>& curve) {
  const fs::path dir(r.dir);
  write_file_atomic(dir / "run.json",
                    "{\"finished\": true, \"control_steps\": 6144, \"eval_control_steps\": 96, "
                    "\"wall_seconds\": 12.5}");
  write_file_atomic(dir / "eval.json", "{\"speed_m_s\": " + std::to_string(speed) + "}");
  std::string h = "iteration,score,speed_m_s,control_steps\n";
  for (size_t k = 0; k < curve.size(); ++k)
    h += std::to_string(k) + ",1," + std::to_string(curve[k]) + "," +
         std::to_string(2048 * (k + 1)) + "\n";
  write_file_atomic(dir / "design_history.csv", h);
}

struct Fixture {
  Sweep s = sweep();
  std::string out = test::temp_dir("batch_summary").string();
  std::vector<BatchRun> runs = plan_batch(s, out);
  Fixture() {
    // trust_region: 0.10, 0.12, 0.14; fixed_rl: 0.05, 0.06 and one unfinished run.
    fake_run(runs[0], 0.10, {0.02, 0.06, 0.10});
    fake_run(runs[1], 0.12, {0.04, 0.08, 0.12});
    fake_run(runs[2], 0.14, {0.00, 0.07, 0.14});
    fake_run(runs[3], 0.05, {0.01, 0.03, 0.05});
    fake_run(runs[4], 0.06, {0.01, 0.02, 0.06});
    write_file_atomic(fs::path(runs[5].dir) / "checkpoint.json", "{}");
  }
};

}  // namespace

TEST_CASE(
    "batch summary: one row per run with its final metric, unfinished runs marked and left out") {
  Fixture f;
  const std::vector<RunResult> r = collect_results(f.s, f.runs);
  REQUIRE(r.size() == 6);
  CHECK(r[1].metric == Approx(0.12));
  CHECK(r[1].control_steps == 6144);
  CHECK(r[1].curve == std::vector<double>{0.04, 0.08, 0.12});
  CHECK_FALSE(r[5].finished);
  const CsvTable t = parse_csv(summary_csv(f.s, r), "summary.csv");
  REQUIRE(t.rows.size() == 6);
  CHECK(t.columns[4] == "speed_m_s");
  CHECK(t.rows[2][4] == Approx(0.14));
  CHECK(t.rows[5][3] == 0.0);  // finished = 0
}

TEST_CASE(
    "batch summary: mean and std across seeds, and steps until half the best mean is reached") {
  Fixture f;
  const std::vector<RunResult> r = collect_results(f.s, f.runs);
  const std::string md = summary_markdown(f.s, r);
  CHECK_THAT(md, Catch::Contains("5 of 6 runs finished"));
  // trust_region: mean 0.12, std 0.02; its mean curve 0.02, 0.07, 0.12 reaches 0.06 at 4096 steps.
  CHECK_THAT(
      md, Catch::Contains("| trust_region (best) | 3 | 0.12 ± 0.02 | 0.1 | 0.14 | 6144 | 4096 |"));
  // fixed_rl: 2 finished seeds, mean 0.055; its curve 0.01, 0.025, 0.055 never reaches 0.06.
  CHECK_THAT(
      md, Catch::Contains("| fixed_rl | 2 | 0.055 ± 0.00707 | 0.05 | 0.06 | 6144 | not reached |"));
  const MeanCurve c = mean_curve(r, f.runs[0].project, "trust_region");
  CHECK(c.steps == std::vector<long long>{2048, 4096, 6144});
  CHECK(c.mean[1] == Approx(0.07));
  CHECK(c.std[0] == Approx(sample_std({0.02, 0.04, 0.0})));
  const CsvTable curves = parse_csv(curves_csv(f.s, r), "curves.csv");
  CHECK(curves.rows.size() == 6);
  CHECK(curves.columns[4] == "speed_m_s_mean");
}

TEST_CASE(
    "batch summary: significance compares the default with each method and states the test's "
    "floor") {
  Fixture f;
  const std::vector<RunResult> r = collect_results(f.s, f.runs);
  const std::string md = significance_markdown(f.s, r);
  const WelchTest w = welch_t_test({0.10, 0.12, 0.14}, {0.05, 0.06});
  const MannWhitneyTest u = mann_whitney_u({0.10, 0.12, 0.14}, {0.05, 0.06});
  CHECK_THAT(md, Catch::Contains(fmt::format("| fixed_rl | 2 | 0.055 | +0.065 | {:.3g} | {:.3g} |",
                                             w.t, w.df)));
  CHECK_THAT(md, Catch::Contains(fmt::format("| 6 | {:.3f} | {:.3f} | +1.00 |", u.p,
                                             u.min_p)));  // U = 6 of 6 pairs
  CHECK(u.min_p == Approx(0.2));  // 3 against 2: the exact test cannot go below 0.2
  CHECK_THAT(md, Catch::Contains("cannot give a p-value below its floor"));
}

TEST_CASE("batch summary: the four files are written into the batch folder") {
  Fixture f;
  write_batch_summary(f.s, collect_results(f.s, f.runs), f.out);
  for (const char* name : {"summary.csv", "summary.md", "curves.csv", "significance.md"})
    CHECK(fs::is_regular_file(fs::path(f.out) / name));
}
