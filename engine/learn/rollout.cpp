#include "engine/learn/rollout.h"

#include <cmath>
#include <exception>
#include <thread>

#include "engine/util/check.h"

namespace squama {

std::vector<EnvSlot> make_env_slots(int envs, std::uint64_t seed,
                                    const std::function<std::unique_ptr<Environment>()>& make_env) {
  std::vector<EnvSlot> slots;
  for (int e = 0; e < envs; ++e)
    slots.push_back(
        {make_env(), Rng(seed, 2 * std::uint64_t(e) + 1), Rng(seed, 2 * std::uint64_t(e) + 2)});
  return slots;
}

int default_workers() {
  return std::max(1u, std::thread::hardware_concurrency());
}

void parallel_blocks(int n, int workers, const std::function<void(int, int)>& fn) {
  workers = std::max(1, std::min(workers, n));
  std::vector<std::exception_ptr> errors(workers);
  auto run = [&](int w) {
    try {
      fn(int(long(n) * w / workers), int(long(n) * (w + 1) / workers));
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) threads.emplace_back(run, w);
  run(0);
  for (auto& t : threads) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

namespace {

struct EnvScratch {
  ActWorkspace ws;
  std::vector<double> raw, norm, mean, action;
  std::vector<EpisodeRecord> episodes;
};

void roll_env(EnvSlot& slot, int e, const ActorCritic& ac, const ObsNormalizer& obs_norm,
              const RewardScaler& rewards, const RolloutSettings& s, RolloutBuffer& buf,
              EnvScratch& x) {
  Environment& env = *slot.env;
  const int no = env.observation_size(), na = env.action_size();
  x.raw.resize(no);
  x.norm.resize(no);
  x.mean.resize(na);
  x.action.resize(na);
  const auto log_std = ac.log_std();
  auto value_of_current = [&] {
    env.observe(x.raw.data());
    obs_norm.apply(x.raw.data(), x.norm.data());
    return critic_value(ac, x.norm.data(), x.ws);
  };
  env.reset(slot.task_rng);
  double ret = 0.0, episode_return = 0.0;
  for (int t = 0; t < s.steps_per_env; ++t) {
    const int i = e * s.steps_per_env + t;
    env.observe(buf.raw_obs.col(i).data());
    obs_norm.apply(buf.raw_obs.col(i).data(), buf.obs.col(i).data());
    act_mean(ac, buf.obs.col(i).data(), x.ws, x.mean.data());
    buf.value[i] = critic_value(ac, buf.obs.col(i).data(), x.ws);
    for (int j = 0; j < na; ++j)
      buf.actions(j, i) = x.mean[j] + std::exp(log_std[j]) * slot.noise_rng.normal();
    buf.logp[i] = gaussian_log_prob(buf.actions.col(i).data(), x.mean.data(), log_std.data(), na);
    const StepResult r = env.step(buf.actions.col(i).data(), slot.task_rng);
    episode_return += r.reward;
    ret = ret * s.gamma + r.reward;
    buf.raw_return[i] = ret;
    double scaled = rewards.scale(r.reward);
    const bool last = t + 1 == s.steps_per_env;
    if (r.truncated && !r.terminated) scaled += s.gamma * value_of_current();
    buf.reward[i] = scaled;
    buf.done[i] = r.done() ? 1 : 0;
    if (r.done()) {
      x.episodes.push_back({episode_return, env.metrics()});
      ret = episode_return = 0.0;
      if (!last) env.reset(slot.task_rng);
    } else if (last) {
      buf.last_value[e] = value_of_current();
    }
  }
}

}  // namespace

void collect_rollout(std::vector<EnvSlot>& slots, const ActorCritic& ac,
                     const ObsNormalizer& obs_norm, const RewardScaler& rewards,
                     const RolloutSettings& s, RolloutBuffer& buf) {
  const int envs = static_cast<int>(slots.size());
  SQUAMA_ASSERT(envs > 0, "a rollout needs environments");
  const int no = slots[0].env->observation_size(), na = slots[0].env->action_size();
  const int n = envs * s.steps_per_env;
  buf.envs = envs;
  buf.steps = s.steps_per_env;
  buf.raw_obs.resize(no, n);
  buf.obs.resize(no, n);
  buf.actions.resize(na, n);
  for (Eigen::VectorXd* v : {&buf.logp, &buf.value, &buf.reward, &buf.raw_return}) v->resize(n);
  buf.last_value = Eigen::VectorXd::Zero(envs);
  buf.done.assign(n, 0);
  std::vector<EnvScratch> scratch(envs);
  parallel_blocks(envs, s.workers, [&](int begin, int end) {
    for (int e = begin; e < end; ++e)
      roll_env(slots[e], e, ac, obs_norm, rewards, s, buf, scratch[e]);
  });
  buf.episodes.clear();
  for (auto& x : scratch)
    buf.episodes.insert(buf.episodes.end(), x.episodes.begin(), x.episodes.end());
}

}  // namespace squama
