// `squama bench rollout`: experience collection speed (rollout/rollout.h) on
// projects/three_link_nav.toml, 8 environments with a freshly initialized
// policy, for each requested worker count. Wall time of the whole rollout,
// best of `repeats`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama {

struct RolloutBenchResult {
  std::string engine;  // the engine that stepped it
  int workers = 0;
  double control_steps_per_s = 0, sim_steps_per_s = 0;
  long control_steps = 0;
  // Beside the speed, what it was measured at: the project's physics step and
  // integrator, and the first rollout's mean reward per control step (as
  // the learner sees it), the same for every worker count: the results do
  // not depend on it.
  double time_step = 0;
  std::string integrator;
  double mean_reward = 0;
};

std::vector<RolloutBenchResult> bench_rollout(const std::string& project_file,
                                              const std::vector<int>& workers, int steps_per_env,
                                              int repeats, const ScaleLibrary& scales,
                                              SimEngine engine = SimEngine::automatic);
nlohmann::json rollout_bench_json(const std::vector<RolloutBenchResult>& results);

}  // namespace squama
