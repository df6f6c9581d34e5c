// A whole training run into a directory: PPO iterations until the step
// budget, after each one curves.csv, policy.json and checkpoint.json written
// atomically (checkpoint last, so it never points past the other files), a
// progress line, and at the end eval.json (deterministic policy).
// With resume, continues from DIR/checkpoint.json: no iteration is lost or
// repeated, and the result is bit-identical to an uninterrupted run.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/learn/checkpoint.h"
#include "engine/learn/engine_check.h"
#include "engine/learn/evaluate.h"

namespace squama {

struct TrainRunOptions {
  std::string out_dir;
  bool resume = false;
  int workers = 1;
  int eval_episodes = 16;
  std::uint64_t eval_seed = 0;  // eval.json episodes
  ActionScaling action;         // written into policy.json
  nlohmann::json observation_layout = nlohmann::json::array();
  nlohmann::json eval_extra = nlohmann::json::object();  // merged into eval.json
  std::function<void(const std::string&)> progress;      // one line per iteration
  int stop_after = 0;  // > 0: stop after this many iterations of this call (tests)
  // Several processes (MPI): each steps its block of environments, all learn
  // the same; only rank 0 writes files and progress.
  const ProcessGroup* group = nullptr;
  // The engine cross-check (engine/learn/engine_check.h): when set, the
  // final evaluation runs again on this environment (Simbody) and both land
  // in eval.json; `engine` and `reference_engine` name them.
  std::function<std::unique_ptr<Environment>()> make_reference_env;
  std::string engine, reference_engine;
};

struct TrainRunResult {
  PpoState state;
  std::vector<CurveRow> curves;
  Evaluation eval;
  std::optional<EngineCheck> engine_check;  // with make_reference_env
  bool finished = false;
};

TrainRunResult train_run(const PpoConfig& cfg,
                         const std::function<std::unique_ptr<Environment>()>& make_env,
                         const TrainRunOptions& opt);

}  // namespace squama
