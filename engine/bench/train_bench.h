// `squama bench train`: training speed with everything a PPO iteration does
// (rollout, normalizer and GAE, 10 epochs of 32 minibatches of Adam steps),
// the default PpoConfig on a navigation project, for each worker count. It
// reports where the time goes (rollout against update) and the return the
// iterations reached, so a faster variant that learns less shows up beside
// its speed.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama {

struct TrainBenchResult {
  std::string engine;  // the engine that stepped it
  int workers = 0;
  int iterations = 0;
  long long control_steps = 0;
  double seconds = 0, rollout_seconds = 0, update_seconds = 0;  // wall, summed over iterations
  double control_steps_per_s = 0;
  double update_us_per_sample = 0;  // update time / (samples x epochs)
  double last_mean_return = 0;      // the last iteration's episodes (NaN if none ended)
};

// `engine`: automatic keeps the project's [simulation] engine.
std::vector<TrainBenchResult> bench_train(const std::string& project_file,
                                          const std::vector<int>& workers, int iterations,
                                          const ScaleLibrary& scales, SimEngine engine = SimEngine::automatic);
nlohmann::json train_bench_json(const std::vector<TrainBenchResult>& results);

}  // namespace squama
