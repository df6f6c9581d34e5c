// Co-design (paper Alg. 2, DESIGN.md "Co-design") and its baselines
// (model/codesign_method.h): each round the design method proposes scale
// orientations (round 0: the project's own), a controller is trained on them
// (the shared one fine-tuned for ppo_iterations_per_design PPO iterations,
// warm start: weights, normalizers and Adam state continue; or a new one per
// design on an equal share of the budget), and the pair is scored by the
// deterministic policy on fixed evaluation episodes. The incumbent is
// re-scored by the same controller every round, and the scores go back to
// the method: the trust region in its local form, so consecutive designs stay
// close.
//
// Any task: the environment factory gives the task; the score is its mean
// evaluation return and its named metrics ride along (task_metrics.h).
// Round 0 trains warmup_iterations more.
//
// The history, replay, incumbent, files and progress are the shared design
// loop's (design_loop.h); its checkpoint carries the controller as payload,
// and policy.json (the controller that gave the best design its score),
// final_policy.json (the controller now) are written before it. A killed run
// resumes: the method replays the recorded rounds (deterministic given its
// Rng and the scores) and the controller continues from the checkpoint,
// identical to an uninterrupted run.
#pragma once

#include "engine/util/process_group.h"

#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/design/command_proposer.h"
#include "engine/design/design_loop.h"
#include "engine/learn/engine_check.h"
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
  std::function<void(const std::string&)> progress;  // one line per round (and every 5 warm-up iterations)
  int stop_after = 0;  // > 0: stop after this many rounds of this call (tests)
  // Several processes (MPI): each steps its block of every rollout's
  // environments (learn/rollout.h); every rank runs the same loop and writes
  // the same files (atomically, by renames), so the run is the same as one
  // process's. Not with method "command" (one external proposer per run).
  const ProcessGroup* group = nullptr;
};

using DesignEnvFactory = std::function<std::unique_ptr<Environment>(const std::vector<double>& orientation)>;

DesignRunResult run_codesign(const Project& project, const DesignEnvFactory& make_env, const CodesignOptions& options);

// The engine cross-check of the final evaluation (engine/learn/engine_check.h):
// a factory of the same environments on Simbody, and the engines' names.
struct ReferenceEngine {
  DesignEnvFactory make_env;  // empty: no cross-check (the run is on Simbody)
  std::string engine, reference_engine;
};

struct FinalEvaluation {
  TaskSummary summary;
  std::optional<EngineCheck> engine_check;
};

// The run's final evaluation, written to DIR/eval.json: policy.json (the
// controller that gave the best design its score) on the best design, on
// `episodes` fresh episodes (seed: the PPO seed + 2,000,003); with a
// reference engine, the same on it (eval.json: engine, engine_check). For a
// finished run.
FinalEvaluation codesign_final_eval(const DesignEnvFactory& make_env, const CodesignOptions& options,
                                    const DesignRunResult& result, const ReferenceEngine& reference = {},
                                    int episodes = 16);

}  // namespace squama
