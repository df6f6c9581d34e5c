#include <catch2/catch.hpp>

#include "engine/learn/actor_critic.h"

using namespace squama;

TEST_CASE("actor critic: a sub-network without a zero input computes the same kept actions and value") {
  ActorCritic ac = make_actor_critic(5, 3, {8, 8});
  Rng rng(2);
  init_actor_critic(ac, rng);
  for (Eigen::Index i = 0; i < ac.params.size(); ++i) ac.params[i] += 0.2 * rng.normal();  // non-trivial output layer
  const ActorCritic sub = sub_actor_critic(ac, 1, 2);
  CHECK(sub.observations() == 4);
  CHECK(sub.actions() == 2);
  CHECK(sub.log_std()[1] == ac.log_std()[1]);
  ActWorkspace a, b;
  for (int k = 0; k < 5; ++k) {
    double full_obs[5] = {0.0, rng.normal(), rng.normal(), rng.normal(), rng.normal()};
    double full[3], part[2];
    act_mean(ac, full_obs, a, full);
    act_mean(sub, full_obs + 1, b, part);
    CHECK(part[0] == Approx(full[0]).epsilon(1e-12));
    CHECK(part[1] == Approx(full[1]).epsilon(1e-12));
    CHECK(critic_value(sub, full_obs + 1, b) == Approx(critic_value(ac, full_obs, a)).epsilon(1e-12));
  }
}
