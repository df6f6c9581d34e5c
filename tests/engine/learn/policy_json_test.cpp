#include <catch2/catch.hpp>

#include "engine/deploy/policy_file.h"
#include "engine/learn/evaluate.h"
#include "engine/learn/policy_json.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;

TEST_CASE("policy json: save then load gives identical actions and passes the deploy reader") {
  ActorCritic ac = make_actor_critic(5, 2, {16, 16});
  Rng rng(4);
  init_actor_critic(ac, rng);
  for (int i = 0; i < ac.params.size(); ++i) ac.params[i] += 0.1 * rng.normal();
  ObsNormalizer n;
  n.stats = RunningMeanStd(5);
  n.stats.mean << 0.1, -0.2, 0.3, 0.0, 1.0;
  n.stats.var << 1.0, 2.0, 0.5, 3.0, 0.25;
  n.stats.count = 77;
  n.fixed = {1, 1, 0, 0, 0};  // two design inputs pass through unscaled
  Policy p{ac, n, joint_limit_scaling({-2.0, -1.0}, {2.0, 1.5})};
  const auto dir = test::temp_dir("policy_json");
  const std::string file = (dir / "policy.json").string();
  write_file_atomic(file, policy_json(p.ac, p.obs_norm, p.action, nlohmann::json::array()).dump(1));
  Policy q = load_policy(file);
  CHECK(q.ac.params == p.ac.params);
  CHECK(q.obs_norm.stats.count == 77);
  CHECK(q.obs_norm.fixed == n.fixed);
  CHECK(q.action.offset[1] == Approx(0.25));
  ActionRule a = deterministic_policy(p), b = deterministic_policy(q);
  for (int k = 0; k < 20; ++k) {
    double obs[5], ua[2], ub[2];
    for (double& o : obs) o = 2.0 * rng.normal();
    a(obs, ua);
    b(obs, ub);
    CHECK(ua[0] == ub[0]);
    CHECK(ua[1] == ub[1]);
  }
  PolicyFile deployed = read_policy_file(file, 5, 2);
  CHECK(deployed.summary["layer_sizes"] == nlohmann::json::array({5, 16, 16, 2}));
}
