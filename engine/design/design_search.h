// A whole design search into a directory (DESIGN.md "A run's outputs"):
// evaluation 0 is the project's own design, then rounds of `batch` proposals
// from the method (or NLopt's sequence), evaluated in parallel on `workers`
// objectives, until `evaluations` designs are scored. After every round
// DIR/design_history.csv, DIR/best_design.json and DIR/checkpoint.json are
// written atomically (checkpoint last). With resume, the search replays
// from DIR/checkpoint.json: methods are deterministic given their Rng and
// the scores they were told, so recorded evaluations are answered from the
// checkpoint and the result is identical to an uninterrupted run.
//
// Only the free links (not [design] frozen) are searched. A design whose
// simulation diverges is recorded (diverged = 1, score empty) and the method
// is told the worst score seen so far.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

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

struct DesignRecord {
  int evaluation = 0;
  int round = 0;
  int restart = 0;
  std::vector<double> orientation;  // rad, every link
  double score = 0.0;               // NaN when diverged
  bool diverged = false;
  double best_score = 0.0;          // best so far
  double region_length = 0.0;       // trust region side [rad] after this round (NaN without one)
  long control_steps = 0;           // cumulative
  double wall_seconds = 0.0;        // cumulative
};

struct DesignSearchResult {
  std::vector<DesignRecord> history;
  int best = 0;  // index into history
  bool finished = false;
};

DesignSearchResult run_design_search(const Project& project, const ObjectiveFactory& objective,
                                     const DesignSearchOptions& options);

// design_history.csv: iteration, evaluation, restart, <link>_deg..., score,
// best_score, tr_side_deg, diverged, control_steps, wall_seconds
// (iteration = round: the design history view plots over it).
std::string design_history_csv(const Project& project, const std::vector<DesignRecord>& history);

}  // namespace squama
