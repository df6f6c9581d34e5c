#include "engine/learn/rollout.h"

#include <cmath>
#include <exception>
#include <thread>

#include "engine/util/byte_pack.h"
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

// Rank r's environments: [first_env(E, R, r), first_env(E, R, r + 1)).
int first_env(int envs, int ranks, int rank) { return int(long(envs) * rank / ranks); }

void pack_env(const RolloutBuffer& b, const EnvSlot& slot, const std::vector<EpisodeRecord>& episodes, int e,
              BytePacker& out) {
  const int T = b.steps, at = e * T;
  out.put(b.raw_obs.col(at).data(), size_t(b.raw_obs.rows()) * T);
  out.put(b.obs.col(at).data(), size_t(b.obs.rows()) * T);
  out.put(b.actions.col(at).data(), size_t(b.actions.rows()) * T);
  for (const Eigen::VectorXd* v : {&b.logp, &b.value, &b.reward, &b.raw_return}) out.put(v->data() + at, T);
  for (int t = 0; t < T; ++t) out.put(b.done[at + t]);
  out.put(b.last_value[e]);
  out.put(int(episodes.size()));
  for (const EpisodeRecord& r : episodes) {
    out.put(r.episode_return);
    out.put(r.metrics.seconds);
    out.put(r.metrics.diverged);
    out.put(int(r.metrics.sums.size()));
    out.put(r.metrics.sums.data(), r.metrics.sums.size());
  }
  out.put(slot.task_rng.state());
  out.put(slot.noise_rng.state());
}

void unpack_env(ByteUnpacker& in, int e, RolloutBuffer& b, EnvSlot& slot, std::vector<EpisodeRecord>& episodes) {
  const int T = b.steps, at = e * T;
  in.get(b.raw_obs.col(at).data(), size_t(b.raw_obs.rows()) * T);
  in.get(b.obs.col(at).data(), size_t(b.obs.rows()) * T);
  in.get(b.actions.col(at).data(), size_t(b.actions.rows()) * T);
  for (Eigen::VectorXd* v : {&b.logp, &b.value, &b.reward, &b.raw_return}) in.get(v->data() + at, T);
  for (int t = 0; t < T; ++t) b.done[at + t] = in.get<unsigned char>();
  b.last_value[e] = in.get<double>();
  episodes.resize(in.get<int>());
  for (EpisodeRecord& r : episodes) {
    r.episode_return = in.get<double>();
    r.metrics.seconds = in.get<double>();
    r.metrics.diverged = in.get<bool>();
    r.metrics.sums.resize(in.get<int>());
    in.get(r.metrics.sums.data(), r.metrics.sums.size());
  }
  slot.task_rng.set_state(in.get<Rng::State>());
  slot.noise_rng.set_state(in.get<Rng::State>());
}

// Every rank's block to every rank (its own included: the same bytes back).
void share_blocks(const ProcessGroup& group, std::vector<EnvSlot>& slots, RolloutBuffer& b,
                  std::vector<EnvScratch>& scratch) {
  const int envs = b.envs, ranks = group.size(), rank = group.rank();
  BytePacker mine;
  for (int e = first_env(envs, ranks, rank); e < first_env(envs, ranks, rank + 1); ++e)
    pack_env(b, slots[e], scratch[e].episodes, e, mine);
  const std::string all = group.allgather(mine.bytes());
  ByteUnpacker in(all);
  for (int e = 0; e < envs; ++e) unpack_env(in, e, b, slots[e], scratch[e].episodes);
  SQUAMA_ASSERT(in.done(), "every rank's rollout block read to its end");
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
  const int ranks = ranks_of(s.group), rank = rank_of(s.group);
  const int first = first_env(envs, ranks, rank), last = first_env(envs, ranks, rank + 1);
  parallel_blocks(last - first, s.workers, [&](int begin, int end) {
    for (int e = first + begin; e < first + end; ++e)
      roll_env(slots[e], e, ac, obs_norm, rewards, s, buf, scratch[e]);
  });
  if (ranks > 1) share_blocks(*s.group, slots, buf, scratch);
  buf.episodes.clear();
  for (auto& x : scratch)
    buf.episodes.insert(buf.episodes.end(), x.episodes.begin(), x.episodes.end());
}

}  // namespace squama
