#include "engine/learn/ppo_update.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "engine/learn/gae.h"

namespace squama {

PpoState make_ppo_state(const PpoConfig& cfg, int observations, int actions, int design_inputs) {
  PpoState s;
  s.ac = make_actor_critic(observations, actions, cfg.hidden);
  s.shuffle_rng = Rng(cfg.seed, 1ULL << 32);
  Rng init(cfg.seed, 0);
  init_actor_critic(s.ac, init);
  s.adam = make_adam(int(s.ac.params.size()));
  s.obs_norm.stats = RunningMeanStd(observations);
  s.obs_norm.clip = cfg.obs_clip;
  s.obs_norm.fix_leading(design_inputs);
  s.rewards.gamma = cfg.gamma;
  s.rewards.clip = cfg.reward_clip;
  return s;
}

namespace {

void gather(const RolloutBuffer& b, const std::vector<int>& order, int from, int count,
            PpoMinibatch& mb) {
  mb.obs.resize(b.obs.rows(), count);
  mb.actions.resize(b.actions.rows(), count);
  for (Eigen::VectorXd* v : {&mb.old_logp, &mb.advantage, &mb.ret, &mb.old_value}) v->resize(count);
  for (int k = 0; k < count; ++k) {
    const int i = order[from + k];
    mb.obs.col(k) = b.obs.col(i);
    mb.actions.col(k) = b.actions.col(i);
    mb.old_logp[k] = b.logp[i];
    mb.advantage[k] = b.advantage[i];
    mb.ret[k] = b.ret[i];
    mb.old_value[k] = b.value[i];
  }
}

}  // namespace

IterationStats ppo_iteration(PpoState& st, std::vector<EnvSlot>& slots, const PpoConfig& cfg,
                             int workers, PpoScratch& x, const ProcessGroup* group) {
  IterationStats out;
  const int iterations = std::max(1, cfg.iterations());
  const double frac = cfg.anneal_lr ? 1.0 - double(st.iteration) / iterations : 1.0;
  out.learning_rate = frac * cfg.learning_rate;

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  RolloutBuffer& b = x.buffer;
  collect_rollout(slots, st.ac, st.obs_norm, st.rewards, {cfg.steps_per_env, workers, cfg.gamma, group},
                  b);
  const int n = b.envs * b.steps;
  const auto t1 = Clock::now();
  st.obs_norm.update(b.raw_obs);
  st.rewards.stats.update(b.raw_return.transpose());

  b.advantage.resize(n);
  b.ret.resize(n);
  for (int e = 0; e < b.envs; ++e) {
    const int at = e * b.steps;
    compute_gae(b.steps, b.reward.data() + at, b.value.data() + at, b.done.data() + at,
                b.last_value[e], cfg.gamma, cfg.gae_lambda, b.advantage.data() + at,
                b.ret.data() + at);
  }

  std::vector<EpisodeMetrics> metrics;
  std::vector<double> returns;
  for (const EpisodeRecord& r : b.episodes) {
    metrics.push_back(r.metrics);
    returns.push_back(r.episode_return);
  }
  out.summary = slots[0].env->summarize(metrics, returns);

  x.order.resize(n);
  const int mbsize = std::max(1, n / cfg.minibatches);
  for (int epoch = 0; epoch < cfg.epochs; ++epoch) {
    std::iota(x.order.begin(), x.order.end(), 0);
    for (int i = n - 1; i > 0; --i)
      std::swap(x.order[i], x.order[st.shuffle_rng.below(std::uint64_t(i) + 1)]);
    for (int from = 0; from + mbsize <= n; from += mbsize) {
      gather(b, x.order, from, mbsize, x.mb);
      out.loss = ppo_loss(st.ac, cfg, x.mb, x.loss_ws, x.grad, workers > 1);
      out.grad_norm = x.grad.norm();
      if (out.grad_norm > cfg.max_grad_norm) x.grad *= cfg.max_grad_norm / (out.grad_norm + 1e-6);
      adam_step(st.adam, AdamSettings{}, out.learning_rate, x.grad, st.ac.params);
    }
  }
  st.iteration += 1;
  st.control_steps += n;
  out.rollout_seconds = std::chrono::duration<double>(t1 - t0).count();
  out.update_seconds = std::chrono::duration<double>(Clock::now() - t1).count();
  return out;
}

}  // namespace squama
