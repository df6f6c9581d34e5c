// The PPO agent's networks: a Gaussian actor (MLP mean, state-independent
// log-std) and a separate critic MLP, all in one flat parameter vector
//   [actor MLP | log_std (actions) | critic MLP]
// so that one Adam state and one global gradient norm cover everything.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "engine/learn/mlp.h"
#include "engine/util/rng.h"

namespace squama {

struct ActorCritic {
  MlpLayout actor, critic;
  int log_std_off = 0;
  Eigen::VectorXd params;

  int observations() const { return actor.inputs(); }
  int actions() const { return actor.outputs(); }
  const double* p() const { return params.data(); }
  Eigen::Map<const Eigen::VectorXd> log_std() const {
    return Eigen::Map<const Eigen::VectorXd>(params.data() + log_std_off, actions());
  }
};

// Layers obs -> hidden... -> actions (actor) and obs -> hidden... -> 1 (critic),
// parameters zero.
ActorCritic make_actor_critic(int observations, int actions, const std::vector<int>& hidden);
// CleanRL's initialization: orthogonal, gain sqrt(2) in hidden layers, 0.01 on
// the actor output, 1 on the critic output; zero biases and log_std.
void init_actor_critic(ActorCritic& ac, Rng& rng);

// The same networks without their first `drop_inputs` inputs and with only
// the first `keep_actions` actions: what remains of a joint design-and-
// control policy when its dropped inputs are 0 (the design-stage flag in the
// control stage), so the result computes exactly the same kept actions.
ActorCritic sub_actor_critic(const ActorCritic& ac, int drop_inputs, int keep_actions);

// log N(a; mean, exp(log_std)) summed over the action dimensions.
double gaussian_log_prob(const double* a, const double* mean, const double* log_std, int n);

// Per-worker scratch for acting one observation at a time.
struct ActWorkspace {
  MlpCache actor, critic;
};
// The actor mean and the critic value for one (normalized) observation.
void act_mean(const ActorCritic& ac, const double* obs, ActWorkspace& ws, double* mean);
double critic_value(const ActorCritic& ac, const double* obs, ActWorkspace& ws);

}  // namespace squama
