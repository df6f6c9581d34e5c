#include "engine/learn/actor_critic.h"

#include <cmath>

namespace squama {

ActorCritic make_actor_critic(int observations, int actions, const std::vector<int>& hidden) {
  ActorCritic ac;
  std::vector<int> sizes{observations};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  std::vector<int> actor_sizes = sizes, critic_sizes = sizes;
  actor_sizes.push_back(actions);
  critic_sizes.push_back(1);
  ac.actor = make_mlp_layout(actor_sizes, 0);
  ac.log_std_off = ac.actor.count;
  ac.critic = make_mlp_layout(critic_sizes, ac.log_std_off + actions);
  ac.params = Eigen::VectorXd::Zero(ac.critic.offset + ac.critic.count);
  return ac;
}

void init_actor_critic(ActorCritic& ac, Rng& rng) {
  ac.params.setZero();
  mlp_init_orthogonal(ac.actor, ac.params.data(), rng, std::sqrt(2.0), 0.01);
  mlp_init_orthogonal(ac.critic, ac.params.data(), rng, std::sqrt(2.0), 1.0);
}

double gaussian_log_prob(const double* a, const double* mean, const double* log_std, int n) {
  constexpr double kHalfLog2Pi = 0.91893853320467274178;
  double lp = 0;
  for (int i = 0; i < n; ++i) {
    const double z = (a[i] - mean[i]) * std::exp(-log_std[i]);
    lp += -0.5 * z * z - log_std[i] - kHalfLog2Pi;
  }
  return lp;
}

void act_mean(const ActorCritic& ac, const double* obs, ActWorkspace& ws, double* mean) {
  mlp_forward(ac.actor, ac.p(), Eigen::Map<const Eigen::VectorXd>(obs, ac.observations()),
              ws.actor);
  for (int i = 0; i < ac.actions(); ++i) mean[i] = ws.actor.output()(i, 0);
}

double critic_value(const ActorCritic& ac, const double* obs, ActWorkspace& ws) {
  mlp_forward(ac.critic, ac.p(), Eigen::Map<const Eigen::VectorXd>(obs, ac.observations()),
              ws.critic);
  return ws.critic.output()(0, 0);
}

}  // namespace squama
