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

namespace squama {

ActorCritic sub_actor_critic(const ActorCritic& ac, int drop, int keep) {
  std::vector<int> hidden(ac.actor.sizes.begin() + 1, ac.actor.sizes.end() - 1);
  ActorCritic out = make_actor_critic(ac.observations() - drop, keep, hidden);
  auto copy = [&](const MlpLayout& from, const MlpLayout& to) {
    for (int l = 0; l < from.layers(); ++l) {
      ConstWeights w(ac.params.data() + from.w_off[l], from.sizes[l + 1], from.sizes[l]);
      Eigen::Map<Eigen::MatrixXd> v(out.params.data() + to.w_off[l], to.sizes[l + 1], to.sizes[l]);
      const int first_in = l == 0 ? drop : 0;
      v = w.block(0, first_in, to.sizes[l + 1], to.sizes[l]);  // output rows: the first ones
      for (int o = 0; o < to.sizes[l + 1]; ++o) out.params[to.b_off[l] + o] = ac.params[from.b_off[l] + o];
    }
  };
  copy(ac.actor, out.actor);
  copy(ac.critic, out.critic);
  for (int j = 0; j < keep; ++j) out.params[out.log_std_off + j] = ac.params[ac.log_std_off + j];
  return out;
}

}  // namespace squama
