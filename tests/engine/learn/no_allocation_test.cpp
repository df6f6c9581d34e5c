// Counts heap allocations by interposing malloc (glibc: __libc_malloc does
// the work). Eigen allocates through malloc, std containers through operator
// new -> malloc, so every heap allocation is seen.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>

#include "engine/learn/ppo_loss.h"

// AddressSanitizer owns malloc; the count runs in the normal build only.
#if defined(__SANITIZE_ADDRESS__)
#define SQUAMA_COUNT_ALLOCATIONS 0
#else
#define SQUAMA_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

#if SQUAMA_COUNT_ALLOCATIONS
extern "C" void* __libc_malloc(std::size_t size);

extern "C" void* malloc(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

using namespace squama;

TEST_CASE(
    "learn hot loop: acting, mlp forward-backward and the PPO loss allocate nothing after "
    "warm-up") {
#if !SQUAMA_COUNT_ALLOCATIONS
  WARN("allocation counting interposes malloc: skipped under AddressSanitizer");
  return;
#endif
  ActorCritic ac = make_actor_critic(12, 2, {64, 64});
  Rng rng(1);
  init_actor_critic(ac, rng);
  PpoConfig cfg;
  PpoMinibatch mb;
  const int m = cfg.minibatch();
  mb.obs = Eigen::MatrixXd::Random(12, m);
  mb.actions = Eigen::MatrixXd::Random(2, m);
  mb.old_logp = Eigen::VectorXd::Random(m);
  mb.advantage = Eigen::VectorXd::Random(m);
  mb.ret = Eigen::VectorXd::Random(m);
  mb.old_value = Eigen::VectorXd::Random(m);
  PpoLossWorkspace ws;
  Eigen::VectorXd grad;
  ActWorkspace act;
  double obs[12] = {0.1, 0.2}, mean[2];
  auto round = [&] {
    ppo_loss(ac, cfg, mb, ws, grad);
    act_mean(ac, obs, act, mean);
    return critic_value(ac, obs, act);
  };
  round();  // warm-up sizes every workspace
  allocations = 0;
  counting = true;
  double v = 0;
  for (int i = 0; i < 10; ++i) v += round();
  counting = false;
  CHECK(std::isfinite(v));
  CHECK(allocations.load() == 0);
  counting = true;  // the counter does see Eigen's allocations
  Eigen::VectorXd probe = Eigen::VectorXd::Zero(1000);
  counting = false;
  CHECK(allocations.load() >= 1);
  CHECK(probe.sum() == 0.0);
}
