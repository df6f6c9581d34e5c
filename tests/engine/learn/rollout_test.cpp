// learn/rollout: experience collection. A counting stand-in environment
// (observation = steps since reset, reward 1 per step, episodes of 5 steps)
// makes every entry of the buffer predictable; the point mass checks that
// threads do not change a bit.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <set>
#include <stdexcept>
#include <thread>

#include "engine/learn/rollout.h"
#include "engine/task/point_mass_navigation.h"

using namespace squama;

namespace {

class Counter final : public Environment {
 public:
  explicit Counter(bool time_limit) : time_limit_(time_limit) {}
  int observation_size() const override { return 1; }
  int action_size() const override { return 1; }
  double control_period() const override { return 0.5; }
  double body_length() const override { return 1.0; }
  void reset(Rng&) override { t_ = 0; }
  void observe(double* obs) const override { obs[0] = t_; }
  StepResult step(const double*, Rng&) override {
    ++t_;
    StepResult r;
    r.reward = 1.0;
    if (t_ == 5) (time_limit_ ? r.truncated : r.terminated) = true;
    return r;
  }
  EpisodeMetrics metrics() const override { return {{double(t_)}, 0.5 * t_, false}; }
  TaskSummary summarize(const std::vector<EpisodeMetrics>& e, const std::vector<double>& r) const override {
    return summary_base(e, r);
  }

 private:
  bool time_limit_;
  int t_ = 0;
};

ObsNormalizer normalizer(int observations) {
  ObsNormalizer n;
  n.stats = RunningMeanStd(observations);
  return n;
}

struct Fixture {
  ActorCritic ac = make_actor_critic(1, 1, {8});
  ObsNormalizer norm = normalizer(1);
  RewardScaler rewards;
  ActWorkspace ws;
  Fixture() {
    Rng rng(3);
    init_actor_critic(ac, rng);
    norm.stats.mean[0] = 2.0;
    norm.stats.var[0] = 4.0;
    rewards.stats.var[0] = 0.25;  // rewards scale by 2
  }
  double value_at(double t) {
    double raw = t, x = 0;
    norm.apply(&raw, &x);
    return critic_value(ac, &x, ws);
  }
};

RolloutBuffer roll(Fixture& f, bool time_limit, int envs, int steps, int workers) {
  std::vector<EnvSlot> slots = make_env_slots(envs, 9, [&] { return std::make_unique<Counter>(time_limit); });
  RolloutSettings s;
  s.steps_per_env = steps;
  s.workers = workers;
  RolloutBuffer buf;
  collect_rollout(slots, f.ac, f.norm, f.rewards, s, buf);
  return buf;
}

}  // namespace

TEST_CASE("rollout: a time-limit end adds gamma V(final observation) to the scaled reward, a true end adds nothing") {
  Fixture f;
  const double scaled = f.rewards.scale(1.0);
  CHECK(scaled == Approx(2.0).epsilon(1e-6));
  for (bool time_limit : {true, false}) {
    INFO((time_limit ? "time limit" : "termination"));
    const RolloutBuffer buf = roll(f, time_limit, 2, 12, 1);
    for (int e = 0; e < 2; ++e)
      for (int t = 0; t < 12; ++t) {
        const int i = e * 12 + t;
        const bool end = t == 4 || t == 9;
        CHECK(bool(buf.done[i]) == end);
        CHECK(buf.raw_obs(0, i) == t % 5);                  // a fresh episode after each end
        CHECK(buf.value[i] == Approx(f.value_at(t % 5)));   // the critic at the normalized observation
        const double expect = scaled + (end && time_limit ? 0.99 * f.value_at(5) : 0.0);
        CHECK(buf.reward[i] == Approx(expect));
      }
  }
}

TEST_CASE("rollout: finished episodes keep their unscaled returns, an unfinished one bootstraps from the last value") {
  Fixture f;
  const RolloutBuffer buf = roll(f, true, 3, 12, 1);
  REQUIRE(buf.episodes.size() == 6);  // two finished episodes per environment, env-major
  for (const EpisodeRecord& ep : buf.episodes) {
    CHECK(ep.episode_return == 5.0);
    CHECK(ep.metrics.sums == std::vector<double>{5.0});
  }
  for (int e = 0; e < 3; ++e) CHECK(buf.last_value[e] == Approx(f.value_at(2)));  // 2 steps into the third
  // The discounted raw return restarts with every episode.
  CHECK(buf.raw_return[4] == Approx(1 + 0.99 + 0.99 * 0.99 + std::pow(0.99, 3) + std::pow(0.99, 4)));
  CHECK(buf.raw_return[5] == 1.0);
}

TEST_CASE("rollout: the buffer is the same bits for 1, 2 and 3 worker threads") {
  Fixture f;
  ActorCritic ac = make_actor_critic(4, 2, {16});
  Rng rng(1);
  init_actor_critic(ac, rng);
  const ObsNormalizer norm = normalizer(4);
  auto buffer = [&](int workers) {
    std::vector<EnvSlot> slots = make_env_slots(6, 5, [] { return std::make_unique<PointMassNavigation>(); });
    RolloutSettings s;
    s.steps_per_env = 150;  // past the 100-step episode end
    s.workers = workers;
    RolloutBuffer buf;
    collect_rollout(slots, ac, norm, f.rewards, s, buf);
    return buf;
  };
  const RolloutBuffer a = buffer(1);
  for (int workers : {2, 3}) {
    const RolloutBuffer b = buffer(workers);
    INFO(workers << " workers");
    CHECK(a.raw_obs == b.raw_obs);
    CHECK(a.actions == b.actions);
    CHECK(a.logp == b.logp);
    CHECK(a.reward == b.reward);
    CHECK(a.last_value == b.last_value);
    CHECK(a.done == b.done);
    REQUIRE(a.episodes.size() == b.episodes.size());
    for (size_t k = 0; k < a.episodes.size(); ++k) CHECK(a.episodes[k].episode_return == b.episodes[k].episode_return);
  }
  CHECK(a.episodes.size() == 6);
}

TEST_CASE("parallel_blocks: contiguous blocks covering 0..n on separate threads, and the first error rethrown") {
  std::vector<int> owner(10, -1);
  std::vector<std::thread::id> ids(3);
  parallel_blocks(10, 3, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) owner[i] = begin;
    ids[begin == 0 ? 0 : begin == 3 ? 1 : 2] = std::this_thread::get_id();
  });
  CHECK(owner == std::vector<int>{0, 0, 0, 3, 3, 3, 6, 6, 6, 6});
  CHECK(std::set<std::thread::id>(ids.begin(), ids.end()).size() == 3);
  CHECK(ids[0] == std::this_thread::get_id());  // the caller runs the first block
  CHECK_THROWS_WITH(parallel_blocks(4, 2, [](int begin, int) {
                      if (begin > 0) throw std::runtime_error("block 2 failed");
                    }),
                    "block 2 failed");
  std::atomic<int> calls{0};
  parallel_blocks(2, 8, [&](int begin, int end) { calls += end - begin; });  // at most one worker per item
  CHECK(calls == 2);
}
