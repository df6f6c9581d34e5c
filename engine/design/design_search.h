// A whole design search into a directory (DESIGN.md "A run's outputs"):
// evaluation 0 is the project's own design, then rounds of `batch` proposals
// from the method (or NLopt's sequence), evaluated in parallel on `workers`
// objectives, until `evaluations` designs are scored. After every round
// DIR/design_history.csv, DIR/best_design.json and DIR/checkpoint.json are
// written atomically by the shared loop (design_loop.h). With resume, the
// search replays from DIR/checkpoint.json: methods are deterministic given
// their Rng and the scores they were told, so recorded evaluations are
// answered from the checkpoint and the result is identical to an
// uninterrupted run.
//
// Only the free links (not [design] frozen) are searched. A design whose
// simulation diverges is recorded (diverged = 1, score empty) and the method
// is told the worst score seen so far.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/design/design_loop.h"
#include "engine/design/design_objective.h"

namespace squama {

struct DesignSearchOptions {
  std::string method = "trust_region";  // trust_region | bo | random | nlopt (and the *_rl spellings)
  int evaluations = 100;                // including evaluation 0 (the project's design)
  int batch = 2;                        // designs per round (nlopt: 1)
  int workers = 1;                      // parallel objectives (results do not depend on it)
  std::uint64_t seed = 0;
  OptimizerSettings settings;           // trust region, candidates, nlopt_algorithm
  std::string out_dir;
  bool resume = false;
  std::string score_name = "score";     // header of the score column's meaning, in best_design.json
  long control_steps_per_evaluation = 0;
  std::function<void(const std::string&)> progress;  // one line per round
  int stop_after = 0;                   // > 0: stop after this many evaluations of this call (tests)
};

DesignRunResult run_design_search(const Project& project, const ObjectiveFactory& objective,
                                     const DesignSearchOptions& options);

}  // namespace squama
