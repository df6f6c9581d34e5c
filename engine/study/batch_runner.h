// Runs a batch: up to `jobs` runs at once, each a child `squama design` or
// `squama codesign` process (killed with the batch, so a killed batch leaves
// checkpoints, never orphans). Finished runs are skipped; partial ones resume.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/study/batch_plan.h"

namespace squama {

struct BatchOptions {
  std::string squama_binary;  // the executable to run (this one)
  int jobs = 1;
  std::function<void(const std::string&)> progress;  // one line per start and finish
  // Over several processes (MPI ranks): this one runs (and prepares) only the
  // runs i with i % ranks == rank, as single-process children; the others'
  // outcomes are left at their defaults for the caller to gather.
  int rank = 0, ranks = 1;
  // Called after each run this process finishes without error (one at a time):
  // the batch writes its interim summary there.
  std::function<void()> run_finished = nullptr;
};

struct RunOutcome {
  RunState before = RunState::pending;  // what the run was when the batch started
  int exit_code = 0;                    // of its process (0 when it was already finished)
  double wall_seconds = 0.0;            // this invocation's
};

// Writes project copies for runs with `set`, then runs what is not finished.
// Outcomes follow `runs`. A run that fails does not stop the others.
std::vector<RunOutcome> run_batch(const Sweep& sweep, const std::vector<BatchRun>& runs,
                                  const BatchOptions& options);

// "12/18 done, 2 running, 4 left; ETA 9 min" (ETA from the mean wall time of
// the runs finished so far in this invocation; "" before the first).
std::string batch_progress_line(int done, int running, int left, int jobs, double mean_run_seconds);

}  // namespace squama
