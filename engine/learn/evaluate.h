// Policy evaluation: whole episodes on one environment with a fixed action
// rule (the deterministic actor mean, zero, or uniform random actions), from
// an explicit seed. Episode k draws its task randomness from stream
// (seed, k), so results do not depend on how many episodes run before it.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "engine/learn/policy_json.h"
#include "engine/task/environment.h"

namespace squama {

// Maps a raw (unnormalized) observation to an action in [-1, 1]^J.
using ActionRule = std::function<void(const double* obs, double* action)>;

ActionRule deterministic_policy(
    const Policy& policy);  // keeps its own workspace; copies the policy
ActionRule zero_actions();
ActionRule random_actions(int actions, std::uint64_t seed);  // uniform in [-1, 1]

// Called after each reset (step -1) and each step of episode `episode`.
using StepObserver = std::function<void(int episode, int step, const Environment& env)>;

struct Evaluation {
  TaskSummary summary;
  std::vector<EpisodeMetrics> episodes;
  std::vector<double> returns;
  long long control_steps = 0;  // simulated, over all episodes
  // Standard error of the mean return (sample std / sqrt(episodes); 0 for one episode).
  double return_standard_error() const;
};

Evaluation evaluate(Environment& env, const ActionRule& rule, int episodes, std::uint64_t seed,
                    const StepObserver& observer = nullptr);

}  // namespace squama
