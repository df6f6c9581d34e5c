// Trust-region co-design (paper Alg. 2, DESIGN.md "Co-design"): one PPO
// controller carried from design to design. Each round the design method
// proposes scale orientations (round 0: the project's own), the controller
// is fine-tuned on them for ppo_iterations_per_design PPO iterations (warm
// start: weights, normalizers and Adam state continue), and the pair is
// scored by the deterministic policy on fixed evaluation seeds; the score
// goes back to the method — the trust region in its local form
// (design_method.h: no global Latin hypercube, restarts around the best), so
// consecutive designs stay close. Baselines on the same budget of control steps:
// "bo" and "random" propose designs the same way, and "fixed" keeps the
// project's design (fixed design + RL).
//
// Score = the mean evaluation return (progress toward the targets in body
// lengths plus the arrival bonuses, per episode): dense from the first round,
// when a barely trained controller reaches no target and every speed is 0.
// The paper's Fig. 6 speed over completed targets, the success rate and the
// net speed are recorded beside it. Round 0 trains warmup_iterations more.
//
// After each round DIR/design_history.csv, best_design.json, policy.json
// (the controller right after the best design's round: it belongs to the best
// design), final_policy.json (the controller now) and checkpoint.json are
// written atomically, checkpoint last.
// A killed run resumes from it: the method replays the recorded rounds
// (deterministic given its Rng and the scores) and the controller continues
// from the checkpoint, identical to an uninterrupted run.
#pragma once

#include <functional>
#include <memory>
#include <utility>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/design/command_proposer.h"
#include "engine/learn/policy_json.h"
#include "engine/learn/ppo_config.h"
#include "engine/learn/ppo_update.h"
#include "engine/model/project.h"
#include "engine/task/environment.h"
#include "engine/task/task_metrics.h"

namespace squama {

struct CodesignOptions {
  std::string method = "trust_region";  // codesign_method.h
  int designs = 40;                     // rounds, the project's design first
  int ppo_iterations_per_design = 2;
  int warmup_iterations = 0;  // extra PPO iterations on the start design (round 0)
  int eval_episodes = 4;
  int workers = 1;
  PpoConfig ppo;  // seed, batch; total_steps is set to designs x iterations x batch
  OptimizerSettings settings;
  CommandProposerSettings proposer;  // method "command": the program, timeout, problem (work_dir: DIR/proposer)
  std::string out_dir;
  bool resume = false;
  ActionScaling action;  // written into the policy files
  nlohmann::json observation_layout = nlohmann::json::array();
  std::function<void(const std::string&)> progress;  // one line per round
  int stop_after = 0;  // > 0: stop after this many rounds of this call (tests)
};

struct CodesignRecord {
  int round = 0;
  std::vector<double> orientation;  // rad, every link
  double score = 0.0;               // mean evaluation return
  double score_se = 0.0;            // its standard error over the episodes
  TaskSummary eval;                 // the task's metrics over the evaluation episodes
  // Earlier rounds' designs (the incumbent) re-scored this round by the
  // controller that scored this one: (round, mean evaluation return).
  std::vector<std::pair<int, double>> refreshed;
  double best_score = 0.0;          // the incumbent's latest score after this round
  double region_length = 0.0;       // trust region side [rad]; NaN without one
  long long control_steps = 0;      // cumulative, training
  long long eval_control_steps = 0; // cumulative, scoring (new designs and re-scored incumbents)
  double wall_seconds = 0.0;        // cumulative
};

struct CodesignResult {
  std::vector<CodesignRecord> history;
  int best = 0;  // the incumbent at the end: the best latest score
  bool finished = false;
};

using DesignEnvFactory = std::function<std::unique_ptr<Environment>(const std::vector<double>& orientation)>;

CodesignResult run_codesign(const Project& project, const DesignEnvFactory& make_env, const CodesignOptions& options);

// The run's final evaluation, written to DIR/eval.json: policy.json (the
// controller that gave the best design its score) on the best design, on
// `episodes` fresh episodes (seed: the PPO seed + 2,000,003). For a finished run.
TaskSummary codesign_final_eval(const DesignEnvFactory& make_env, const CodesignOptions& options,
                               const CodesignResult& result, int episodes = 16);

// design_history.csv of a co-design run: iteration, <link>_deg..., score,
// score_se, centre (the round re-scored), centre_score, best_score,
// tr_side_deg, <the task's metrics>, diverged_episodes, control_steps,
// eval_control_steps, wall_seconds.
std::string codesign_history_csv(const Project& project, const std::vector<CodesignRecord>& history);

}  // namespace squama
