// The PPO loss on one minibatch and its gradient with respect to every
// parameter of an ActorCritic (CleanRL's loss, term by term):
//   ratio = exp(logp_new - logp_old)
//   pg    = mean(max(-A ratio, -A clip(ratio, 1 - c, 1 + c)))
//   v     = 0.5 mean(max((V - R)^2, (V_old + clip(V - V_old, -c, c) - R)^2))   (clip_vloss)
//   loss  = pg - ent_coef * entropy + vf_coef * v
// A is normalized within the minibatch when norm_adv is set.
#pragma once

#include <Eigen/Dense>

#include "engine/learn/actor_critic.h"
#include "engine/learn/ppo_config.h"

namespace squama {

struct PpoMinibatch {       // one column / entry per sample
  Eigen::MatrixXd obs;      // normalized observations (obs x M)
  Eigen::MatrixXd actions;  // sampled (unclipped) actions (act x M)
  Eigen::VectorXd old_logp, advantage, ret, old_value;
};

struct PpoLossParts {
  double total = 0, policy = 0, value = 0, entropy = 0;
  double approx_kl = 0, clip_fraction = 0;
};

struct PpoLossWorkspace {
  ActWorkspace nets;
  Eigen::MatrixXd d_mean, d_value;
  Eigen::VectorXd adv;
};

// Sets grad (resized to the parameter count) to dloss/dparams. `parallel`:
// the value term on a second thread (the same result).
PpoLossParts ppo_loss(const ActorCritic& ac, const PpoConfig& cfg, const PpoMinibatch& mb,
                      PpoLossWorkspace& ws, Eigen::VectorXd& grad, bool parallel = false);

}  // namespace squama
