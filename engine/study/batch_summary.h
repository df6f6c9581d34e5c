// What a finished batch reports, from the run folders alone (so a resumed or
// re-summarized batch reports the same):
//   summary.csv       one row per run: its final metric, budget and wall time
//   summary.md        per project and method: mean +- std, min and max of the
//                     final metric, and control steps until the mean curve
//                     reaches a fraction of the best method's final mean
//   curves.csv        the curve column against control steps: mean and std
//                     across seeds per project and method, round by round
//   significance.md   the default method against every other per project:
//                     Welch's t-test and the exact Mann-Whitney U, with
//                     effect sizes and what n allows
// Higher is better for every metric (squama's searches maximize).
#pragma once

#include <string>
#include <vector>

#include "engine/model/sweep.h"
#include "engine/study/batch_plan.h"

namespace squama {

struct RunResult {
  const BatchRun* run = nullptr;
  bool finished = false;
  double metric = 0.0;          // NaN when the run has none
  long long control_steps = 0;  // training or simulated, as run.json counts them
  long long eval_control_steps = 0;
  double wall_seconds = 0.0;           // run.json's, summed over resumptions by the run itself
  std::vector<long long> curve_steps;  // design_history.csv: control_steps per round
  std::vector<double> curve;           // ... and the curve column (NaN cells kept)
};

// Reads every run's run.json, eval.json (codesign) or best_design.json
// (design) and, with `curves`, design_history.csv. Missing files leave a run
// unfinished.
std::vector<RunResult> collect_results(const Sweep& sweep, const std::vector<BatchRun>& runs,
                                       bool curves = true);

std::string summary_csv(const Sweep& sweep, const std::vector<RunResult>& results);
std::string summary_markdown(const Sweep& sweep, const std::vector<RunResult>& results);
std::string curves_csv(const Sweep& sweep, const std::vector<RunResult>& results);
std::string significance_markdown(const Sweep& sweep, const std::vector<RunResult>& results);

// The mean curve of one project and method across its finished seeds.
struct MeanCurve {
  std::vector<long long> steps;
  std::vector<double> mean, std;
  std::vector<int> n;  // seeds with a value at that round
};
MeanCurve mean_curve(const std::vector<RunResult>& results, const std::string& project,
                     const std::string& method);

// Writes the four files into `out_dir` atomically.
void write_batch_summary(const Sweep& sweep, const std::vector<RunResult>& results,
                         const std::string& out_dir);

}  // namespace squama
