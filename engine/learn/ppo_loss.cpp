#include "engine/learn/ppo_loss.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace squama {

namespace {

// The policy and entropy terms: the actor's parameters and log-std only.
void policy_term(const ActorCritic& ac, const PpoConfig& cfg, const PpoMinibatch& mb,
                 PpoLossWorkspace& ws, Eigen::VectorXd& grad, PpoLossParts& out) {
  const int m = static_cast<int>(mb.obs.cols());
  const int na = ac.actions();
  ws.adv = mb.advantage;
  if (cfg.norm_adv && m > 1) {
    const double mean = ws.adv.mean();
    const double sd =
        std::sqrt((ws.adv.array() - mean).square().sum() / (m - 1));  // unbiased, as torch
    ws.adv = (ws.adv.array() - mean) / (sd + 1e-8);
  }

  // Policy term.
  mlp_forward(ac.actor, ac.p(), mb.obs, ws.nets.actor);
  const Eigen::MatrixXd& mean = ws.nets.actor.output();
  const auto log_std = ac.log_std();
  ws.d_mean.resize(na, m);
  Eigen::VectorXd d_log_std = Eigen::VectorXd::Zero(na);
  for (int i = 0; i < m; ++i) {
    const double lp =
        gaussian_log_prob(mb.actions.col(i).data(), mean.col(i).data(), log_std.data(), na);
    const double log_ratio = lp - mb.old_logp[i];
    const double ratio = std::exp(log_ratio);
    const double a = ws.adv[i];
    const double clipped = std::clamp(ratio, 1.0 - cfg.clip_coef, 1.0 + cfg.clip_coef);
    const double unclipped_loss = -a * ratio, clipped_loss = -a * clipped;
    out.policy += std::max(unclipped_loss, clipped_loss);
    out.approx_kl += (ratio - 1.0) - log_ratio;
    if (std::abs(ratio - 1.0) > cfg.clip_coef) out.clip_fraction += 1.0;
    // d/dlogp of the max: the unclipped branch when active (the clipped one is constant in theta).
    const double d_lp = unclipped_loss >= clipped_loss ? -a * ratio / m : 0.0;
    for (int j = 0; j < na; ++j) {
      const double inv_var = std::exp(-2.0 * log_std[j]);
      const double diff = mb.actions(j, i) - mean(j, i);
      ws.d_mean(j, i) = d_lp * diff * inv_var;
      d_log_std[j] += d_lp * (diff * diff * inv_var - 1.0);
    }
  }
  out.policy /= m;
  out.approx_kl /= m;
  out.clip_fraction /= m;
  mlp_backward(ac.actor, ac.p(), ws.d_mean, ws.nets.actor, grad.data());

  // Entropy of the diagonal Gaussian: sum(log_std) + n/2 log(2 pi e); d/dlog_std = 1.
  constexpr double kHalfLog2PiE = 1.4189385332046727;
  out.entropy = log_std.sum() + na * kHalfLog2PiE;
  grad.segment(ac.log_std_off, na) += d_log_std - cfg.ent_coef * Eigen::VectorXd::Ones(na);
}

// The value term: the critic's parameters only.
void value_term(const ActorCritic& ac, const PpoConfig& cfg, const PpoMinibatch& mb,
                PpoLossWorkspace& ws, Eigen::VectorXd& grad, PpoLossParts& out) {
  const int m = static_cast<int>(mb.obs.cols());
  mlp_forward(ac.critic, ac.p(), mb.obs, ws.nets.critic);
  const Eigen::MatrixXd& v = ws.nets.critic.output();
  ws.d_value.resize(1, m);
  for (int i = 0; i < m; ++i) {
    const double u = v(0, i) - mb.ret[i];
    double loss = u * u, d = u;
    if (cfg.clip_vloss) {
      const double dv = v(0, i) - mb.old_value[i];
      const double vc = mb.old_value[i] + std::clamp(dv, -cfg.clip_coef, cfg.clip_coef);
      const double c = vc - mb.ret[i];
      if (c * c > loss) {
        loss = c * c;
        d = std::abs(dv) < cfg.clip_coef ? c : 0.0;
      }
    }
    out.value += 0.5 * loss;
    ws.d_value(0, i) = cfg.vf_coef * d / m;
  }
  out.value /= m;
  mlp_backward(ac.critic, ac.p(), ws.d_value, ws.nets.critic, grad.data());
}

}  // namespace

PpoLossParts ppo_loss(const ActorCritic& ac, const PpoConfig& cfg, const PpoMinibatch& mb,
                      PpoLossWorkspace& ws, Eigen::VectorXd& grad, bool parallel) {
  grad.setZero(ac.params.size());
  PpoLossParts out;
  // The two terms touch disjoint parameters (and workspace): on two threads
  // the result is the same, bit for bit, as in sequence.
  if (parallel) {
    PpoLossParts value;
    std::thread critic([&] { value_term(ac, cfg, mb, ws, grad, value); });
    policy_term(ac, cfg, mb, ws, grad, out);
    critic.join();
    out.value = value.value;
  } else {
    policy_term(ac, cfg, mb, ws, grad, out);
    value_term(ac, cfg, mb, ws, grad, out);
  }
  out.total = out.policy - cfg.ent_coef * out.entropy + cfg.vf_coef * out.value;
  return out;
}

}  // namespace squama
