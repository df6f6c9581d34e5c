// One PPO iteration: collect a rollout, update the normalizers from it,
// compute GAE, then `epochs` passes of shuffled minibatches, each an Adam
// step on the clipped loss with the global gradient norm clipped to
// max_grad_norm; the learning rate anneals linearly to 0 over the iterations.
#pragma once

#include "engine/learn/adam.h"
#include "engine/learn/ppo_config.h"
#include "engine/learn/ppo_loss.h"
#include "engine/learn/rollout.h"
#include "engine/task/task_metrics.h"

namespace squama {

// Everything training carries from one iteration to the next (a checkpoint).
struct PpoState {
  ActorCritic ac;
  AdamState adam;
  ObsNormalizer obs_norm;
  RewardScaler rewards;
  Rng shuffle_rng;
  int iteration = 0;  // completed iterations
  long long control_steps = 0;
};

// Networks initialized from stream (seed, 0); shuffles from stream (seed, 1 << 32).
// The first `design_inputs` observation entries get a fixed scaling
// (Environment::design_inputs, ObsNormalizer).
PpoState make_ppo_state(const PpoConfig& cfg, int observations, int actions, int design_inputs = 0);

struct IterationStats {
  TaskSummary summary;  // over the episodes completed in the rollout
  PpoLossParts loss;  // of the last minibatch
  double learning_rate = 0;
  double grad_norm = 0;  // before clipping, last minibatch
  // Wall time (diagnostics only: no result depends on them).
  double rollout_seconds = 0, update_seconds = 0;
};

struct PpoScratch {
  RolloutBuffer buffer;
  PpoMinibatch mb;
  PpoLossWorkspace loss_ws;
  Eigen::VectorXd grad;
  std::vector<int> order;
};

// With a process group, every rank calls it with the same state and slots;
// each steps its block of environments (RolloutSettings::group) and all take
// the same update.
IterationStats ppo_iteration(PpoState& state, std::vector<EnvSlot>& slots, const PpoConfig& cfg,
                             int workers, PpoScratch& scratch, const ProcessGroup* group = nullptr);

}  // namespace squama
