// Parallel experience collection: E environments, each stepped for T control
// steps by one of N worker threads (contiguous blocks of environments). The
// model (SimModel) and the networks are shared read-only; every environment
// owns its simulator and two random streams (task randomness, action noise),
// so the buffer does not depend on N or on thread timing: same seed, same
// bits, for any worker count.
//
// Each rollout starts fresh episodes; a time-limit end (inside the rollout or
// at its end) is bootstrapped with the critic: gamma V(s_final) is added to the
// scaled reward (CleanRL does not bootstrap truncations; our episodes have no
// time in the observation, so the bootstrap is the unbiased choice).
// The normalizers are frozen during a rollout and updated from its raw data
// afterwards in a fixed order (CleanRL's gym wrappers update per step, which
// would make results depend on thread interleaving).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <vector>

#include "engine/learn/actor_critic.h"
#include "engine/learn/running_stats.h"
#include "engine/task/environment.h"
#include "engine/util/process_group.h"

namespace squama {

struct EnvSlot {
  std::unique_ptr<Environment> env;
  Rng task_rng, noise_rng;
};

// Environment e gets streams (seed, 2e + 1) and (seed, 2e + 2).
std::vector<EnvSlot> make_env_slots(int envs, std::uint64_t seed,
                                    const std::function<std::unique_ptr<Environment>()>& make_env);

struct EpisodeRecord {
  double episode_return = 0.0;  // unscaled reward sum
  EpisodeMetrics metrics;
};

struct RolloutBuffer {
  int envs = 0, steps = 0;  // sample i = e * steps + t
  Eigen::MatrixXd raw_obs, obs, actions;
  Eigen::VectorXd logp, value, reward, raw_return, advantage, ret, last_value;
  std::vector<unsigned char> done;
  std::vector<EpisodeRecord> episodes;  // completed episodes, env-major order
};

struct RolloutSettings {
  int steps_per_env = 256;
  int workers = 1;
  double gamma = 0.99;
  // Over several processes (MPI ranks), rank r steps the contiguous block of
  // environments [E r / R, E (r + 1) / R) on its workers; then every rank
  // receives every block (samples, episodes and the environments' random
  // streams), so the buffer and the slots' streams are bit-identical to a
  // single process's and every rank's learner takes the same update.
  const ProcessGroup* group = nullptr;
};

// Fills `buf` (resized as needed) with one rollout of every slot, sampling
// actions from the Gaussian policy. Advantages are not computed here. Every
// process of settings.group calls it with the same slots, networks and
// normalizers.
void collect_rollout(std::vector<EnvSlot>& slots, const ActorCritic& ac,
                     const ObsNormalizer& obs_norm, const RewardScaler& rewards,
                     const RolloutSettings& settings, RolloutBuffer& buf);

// Runs fn(begin, end) over [0, n) split into `workers` contiguous blocks on
// threads (the caller's thread does the first block); rethrows the first error.
void parallel_blocks(int n, int workers, const std::function<void(int, int)>& fn);

// Number of hardware threads (at least 1).
int default_workers();

}  // namespace squama
