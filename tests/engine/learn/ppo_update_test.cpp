// learn/ppo_update: one PPO iteration's bookkeeping on the point mass: the
// annealed learning rate, the normalizers fed from the rollout, the clipped
// gradient, the counters a checkpoint carries, and a state built from a seed.
#include <catch2/catch.hpp>

#include "engine/learn/ppo_update.h"
#include "engine/task/point_mass_navigation.h"

using namespace squama;

namespace {

PpoConfig small() {
  PpoConfig cfg;
  cfg.seed = 2;
  cfg.envs = 2;
  cfg.steps_per_env = 64;
  cfg.minibatches = 4;
  cfg.epochs = 3;
  cfg.hidden = {8};
  cfg.total_steps = 4 * cfg.batch();
  return cfg;
}

std::vector<EnvSlot> slots(const PpoConfig& cfg) {
  return make_env_slots(cfg.envs, cfg.seed, [] { return std::make_unique<PointMassNavigation>(); });
}

}  // namespace

TEST_CASE("ppo_update: the learning rate anneals linearly to 0 over the budget, or stays put") {
  for (bool anneal : {true, false}) {
    PpoConfig cfg = small();
    cfg.anneal_lr = anneal;
    PpoState st = make_ppo_state(cfg, 4, 2);
    std::vector<EnvSlot> s = slots(cfg);
    PpoScratch x;
    for (int it = 0; it < 4; ++it) {
      const IterationStats out = ppo_iteration(st, s, cfg, 1, x);
      CHECK(out.learning_rate == Approx(cfg.learning_rate * (anneal ? 1.0 - it / 4.0 : 1.0)));
    }
  }
}

TEST_CASE("ppo_update: an iteration feeds the normalizers from its rollout and advances the checkpoint counters") {
  const PpoConfig cfg = small();
  PpoState st = make_ppo_state(cfg, 4, 2);
  std::vector<EnvSlot> s = slots(cfg);
  PpoScratch x;
  const Eigen::VectorXd before = st.ac.params;
  ppo_iteration(st, s, cfg, 1, x);
  const Eigen::MatrixXd& raw = x.buffer.raw_obs;
  REQUIRE(raw.cols() == cfg.batch());
  // Starting from count ~0, mean 0, var 1, the statistics become the batch's.
  CHECK(st.obs_norm.stats.mean.isApprox(raw.rowwise().mean(), 1e-6));
  CHECK(st.iteration == 1);
  CHECK(st.control_steps == cfg.batch());
  CHECK(st.adam.t == cfg.epochs * cfg.minibatches);
  CHECK(st.ac.params != before);
  // GAE filled the advantages and returns of the whole batch.
  CHECK(x.buffer.advantage.size() == cfg.batch());
  CHECK(x.buffer.ret.isApprox(x.buffer.advantage + x.buffer.value));
}

TEST_CASE("ppo_update: the gradient handed to Adam never exceeds max_grad_norm") {
  PpoConfig cfg = small();
  cfg.max_grad_norm = 1e-3;  // far below the point mass's gradients
  PpoState st = make_ppo_state(cfg, 4, 2);
  std::vector<EnvSlot> s = slots(cfg);
  PpoScratch x;
  const IterationStats out = ppo_iteration(st, s, cfg, 1, x);
  INFO("gradient norm before clipping " << out.grad_norm);
  CHECK(out.grad_norm > cfg.max_grad_norm);
  CHECK(x.grad.norm() <= cfg.max_grad_norm * (1 + 1e-9));
}

TEST_CASE("ppo_update: a state is a function of its seed, with the design inputs' scaling fixed") {
  const PpoConfig cfg = small();
  const PpoState a = make_ppo_state(cfg, 6, 2, 2), b = make_ppo_state(cfg, 6, 2, 2);
  PpoConfig other = cfg;
  other.seed = 3;
  const PpoState c = make_ppo_state(other, 6, 2, 2);
  CHECK(a.ac.params == b.ac.params);
  CHECK(a.ac.params != c.ac.params);
  CHECK(a.obs_norm.is_fixed(0));
  CHECK(a.obs_norm.is_fixed(1));
  CHECK_FALSE(a.obs_norm.is_fixed(2));
  CHECK(a.obs_norm.clip == cfg.obs_clip);
  CHECK(a.rewards.gamma == cfg.gamma);
  CHECK(a.iteration == 0);
  CHECK(a.control_steps == 0);
}
