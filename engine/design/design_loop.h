// The loop every design run shares, frozen-control search (`squama design`)
// and co-design (`squama codesign`): the history of scored designs, replay on
// resume, the incumbent, the run folder's files and the progress line. What
// differs (how a design is scored: a simulation, or PPO fine-tuning plus
// evaluation episodes; what else the checkpoint carries: the controller) stays
// with the caller, which proposes through the ask/tell DesignMethod.
//
// Files, written atomically by write() after every round, checkpoint last:
//   design_history.csv  iteration (the round), evaluation, restart,
//                       <link>_deg..., score, score_se, centre, centre_score
//                       (the last earlier design re-scored at this
//                       evaluation), best_score, tr_side_deg, diverged,
//                       [the task's metrics..., diverged_episodes when the
//                       scores come from episodes], control_steps,
//                       eval_control_steps, wall_seconds
//   best_design.json    the incumbent: orientation_deg/_rad, its latest score,
//                       objective, evaluation, round, the identity (method,
//                       seed, ...) and its task metrics
//   checkpoint.json     format, the identity, every record, the caller's payload
// A resumed loop reads the checkpoint back: the identity must match, and the
// caller replays the recorded evaluations (replay()) to bring its method and
// Rng to the same state, so the result is identical to an uninterrupted run.
#pragma once

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/project.h"
#include "engine/task/task_metrics.h"

namespace squama {

struct DesignRecord {
  int evaluation = 0;               // index in the history
  int round = 0;                    // the method's round (a batch of proposals)
  int restart = 0;                  // the method's restarts when it proposed this one
  std::vector<double> orientation;  // rad, every link
  bool diverged = false;            // the simulation diverged: no score
  double score = 0.0;               // NaN when diverged
  double score_se = 0.0;            // standard error over the scoring episodes (NaN: a deterministic score)
  // Earlier designs (the incumbent) re-scored at this evaluation by what
  // scored this one: (evaluation, score). They replace the older scores.
  std::vector<std::pair<int, double>> refreshed;
  TaskSummary eval;                 // the task's metrics over the scoring episodes (none for open loop)
  double best_score = 0.0;          // the incumbent's latest score after this evaluation
  double region_length = 0.0;       // trust region side [rad] after it (NaN without one)
  long long control_steps = 0;      // cumulative, training or simulated
  long long eval_control_steps = 0; // cumulative, scoring episodes
  double wall_seconds = 0.0;        // cumulative
};

struct DesignRunResult {
  std::vector<DesignRecord> history;
  int best = 0;  // the incumbent at the end: the best latest score
  bool finished = false;
};

struct DesignLoopSettings {
  std::string format;                                // checkpoint format, e.g. "squama-design-checkpoint-2"
  nlohmann::json identity = nlohmann::json::object();  // what a resume must match: method, seed, ...
  std::string out_dir;
  bool resume = false;
  int evaluations = 0;     // the budget: designs to score
  std::string objective;   // best_design.json "objective": what the score means
  // The task's metric names (Environment::summarize; none for open loop):
  // every resumed record must carry exactly these.
  std::vector<std::string> metric_names;
  std::function<void(const std::string&)> progress;  // one line per round
};

class DesignLoop {
 public:
  // With resume, reads DIR/checkpoint.json (UserError naming the file and field).
  // The loop keeps a reference to `project`, which must outlive it.
  DesignLoop(const Project& project, DesignLoopSettings settings);
  DesignLoop(Project&& project, DesignLoopSettings settings) = delete;  // would dangle

  // Resume: how many evaluations are recorded, and the caller's payload
  // (null when not resuming).
  int recorded() const { return static_cast<int>(cached_.size()); }
  const nlohmann::json& payload() const { return payload_; }
  // Evaluation e's record when it is recorded, else null. Throws when the
  // caller's design differs from the recorded one (the project, method or
  // seed changed since the checkpoint).
  const DesignRecord* replay(int evaluation, const std::vector<double>& orientation) const;
  // The recorded design of evaluation e, for proposers that are not
  // functions of their Rng (an external program is not asked again).
  const std::vector<double>& recorded_design(int evaluation) const;

  // Appends r (evaluation = the next index; its refreshed scores replace the
  // older ones) and sets r.best_score; returns the stored record.
  DesignRecord& add(DesignRecord r);
  const std::vector<DesignRecord>& history() const { return result_.history; }
  std::vector<DesignRecord>& history() { return result_.history; }
  int size() const { return static_cast<int>(result_.history.size()); }
  bool done() const { return size() >= settings_.evaluations; }
  // The incumbent (best latest score, -1 before any finite one), a design's
  // latest score, whether the last add() re-scored or scored it, the worst
  // finite score so far (+inf before one).
  int best() const { return best_; }
  double latest(int evaluation) const { return latest_.at(static_cast<size_t>(evaluation)); }
  bool fresh(int evaluation) const { return fresh_.at(static_cast<size_t>(evaluation)); }
  double worst() const { return worst_; }
  DesignRunResult result() const;

  // Writes the three files (payload into the checkpoint).
  void write(const nlohmann::json& payload) const;
  // "<head>  best B at (a, b, c) deg  tr T deg  wall W s  ETA E s" to the
  // progress callback: the ETA from the work done by this process and the
  // work left, in the caller's units (evaluations, PPO iterations).
  void progress(const std::string& head, double work_done, double work_left) const;

 private:
  void load();

  const Project& p_;
  DesignLoopSettings settings_;
  std::vector<DesignRecord> cached_;
  nlohmann::json payload_;
  DesignRunResult result_;
  std::vector<double> latest_;
  std::vector<bool> fresh_;
  int best_ = -1;
  double worst_;
  std::chrono::steady_clock::time_point t0_;
};

// design_history.csv (the columns above).
std::string design_history_csv(const Project& project, const std::vector<DesignRecord>& history);

}  // namespace squama
