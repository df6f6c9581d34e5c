// PPO hyperparameters. Defaults are CleanRL's ppo_continuous_action.py; the
// one change is the environment count (CleanRL: 1 env x 2048 steps), here
// 8 envs x 256 steps = the same 2048-step batch, so rollouts split over
// workers. Each rollout starts fresh episodes (the end of a rollout is a
// time-limit truncation, bootstrapped), which makes an iteration boundary a
// complete checkpoint.
#pragma once

#include <cstdint>
#include <vector>

namespace squama {

struct PpoConfig {
  std::uint64_t seed = 1;
  long long total_steps = 1'000'000;  // control steps over all envs
  int envs = 8;
  int steps_per_env = 256;  // per rollout; batch = envs * steps_per_env
  int epochs = 10;
  int minibatches = 32;
  double learning_rate = 3e-4;
  bool anneal_lr = true;
  double gamma = 0.99;
  double gae_lambda = 0.95;
  double clip_coef = 0.2;
  bool clip_vloss = true;
  bool norm_adv = true;
  double ent_coef = 0.0;
  double vf_coef = 0.5;
  double max_grad_norm = 0.5;
  double obs_clip = 10.0;
  double reward_clip = 10.0;
  std::vector<int> hidden{64, 64};

  int batch() const { return envs * steps_per_env; }
  int minibatch() const { return batch() / minibatches; }
  int iterations() const { return int(total_steps / batch()); }
};

}  // namespace squama
