#include <catch2/catch.hpp>

#include "engine/learn/ppo_loss.h"

using namespace squama;

namespace {

// A minibatch whose ratios and value changes straddle the clip boundaries, so
// every branch of the loss is exercised.
PpoMinibatch make_batch(const ActorCritic& ac, Rng& rng, int m) {
  PpoMinibatch mb;
  mb.obs.resize(ac.observations(), m);
  mb.actions.resize(ac.actions(), m);
  for (int i = 0; i < mb.obs.size(); ++i) mb.obs.data()[i] = rng.normal();
  for (int i = 0; i < mb.actions.size(); ++i) mb.actions.data()[i] = rng.normal();
  mb.old_logp.resize(m);
  mb.advantage.resize(m);
  mb.ret.resize(m);
  mb.old_value.resize(m);
  ActWorkspace ws;
  std::vector<double> mean(ac.actions());
  for (int i = 0; i < m; ++i) {
    act_mean(ac, mb.obs.col(i).data(), ws, mean.data());
    const double lp =
        gaussian_log_prob(mb.actions.col(i).data(), mean.data(), ac.log_std().data(), ac.actions());
    mb.old_logp[i] = lp + 0.5 * rng.normal();
    mb.advantage[i] = rng.normal();
    mb.old_value[i] = critic_value(ac, mb.obs.col(i).data(), ws) + 0.4 * rng.normal();
    mb.ret[i] = rng.normal();
  }
  return mb;
}

}  // namespace

TEST_CASE("ppo loss: analytic gradient matches finite differences on every parameter") {
  ActorCritic ac = make_actor_critic(3, 2, {8, 8});
  Rng rng(11);
  init_actor_critic(ac, rng);
  for (int i = 0; i < ac.params.size(); ++i)
    ac.params[i] += 0.3 * rng.normal();  // leave the init's near-zero output
  PpoConfig cfg;
  cfg.ent_coef = 0.01;  // exercise the entropy term as well
  PpoMinibatch mb = make_batch(ac, rng, 16);
  PpoLossWorkspace ws;
  Eigen::VectorXd g, unused;
  PpoLossParts parts = ppo_loss(ac, cfg, mb, ws, g);
  CHECK(parts.clip_fraction > 0.0);
  CHECK(parts.clip_fraction < 1.0);
  double worst = 0;
  const double h = 1e-6;
  for (int i = 0; i < ac.params.size(); ++i) {
    ActorCritic a = ac, b = ac;
    a.params[i] += h;
    b.params[i] -= h;
    const double fd =
        (ppo_loss(a, cfg, mb, ws, unused).total - ppo_loss(b, cfg, mb, ws, unused).total) / (2 * h);
    worst = std::max(worst, std::abs(fd - g[i]));
  }
  // Kinks of max/clip sit on measure-zero sets; random data misses them.
  CHECK(worst < 1e-6);
}
