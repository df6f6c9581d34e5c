// PPO learns point navigation on the simulated robot (projects/three_link_nav.toml),
// and the controller it learns can be shared by the designs of a co-design
// trust region: the design inputs have a fixed scaling (ObsNormalizer::fixed),
// so a design a few degrees away is not read as an extreme input.
//
// Measured (seed 1, 22 iterations = 45,056 control steps, 16 episodes at seed 7):
//   trained policy on its own design: return 16.2, success 0.89
//   zero actions: return 0, success 0; uniform random actions: return -3.8, success 0.16
//   designs within half the co-design initial side (15 deg) of the trained one:
//     returns 9.2 - 14.5, mean 11.2 = 69% of the nominal
//   before the fixed scaling (running statistics of cos d, sin d collapsed to
//   ~1e-9 variance): 0.9 of 8.0 (11%) with the head turned 10 deg.
// Bounds sit between: return > 8 and success > 0.6 (random 0.16); nearby designs
// keep >= 50% of the nominal return on average and >= 25% each.
#include <catch2/catch.hpp>

#include "engine/learn/engine_check.h"
#include "engine/learn/train_run.h"
#include "engine/problem/navigation_problem.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("claim: PPO learns point navigation on the simulated robot, the same on Simbody as on the planar kernel, and nearby designs keep most of its return") {
  const NavigationProblem nav = load_navigation_problem(test::project_path("three_link_nav.toml").string(), "",
                                                        test::shipped_scales());
  PpoConfig cfg;
  cfg.seed = 1;
  cfg.total_steps = 22 * cfg.batch();
  TrainRunOptions o;
  o.out_dir = test::temp_dir("claim_shared_controller").string();
  o.workers = 2;
  o.eval_episodes = 1;
  o.action = nav.action_scaling();
  const TrainRunResult r = train_run(cfg, [&nav] { return nav.make_env(); }, o);
  REQUIRE(r.finished);
  // The design inputs (cos d_i, sin d_i of 3 links) are fixed, the rest normalized.
  for (int i = 0; i < 6; ++i) CHECK(r.state.obs_norm.is_fixed(i));
  CHECK_FALSE(r.state.obs_norm.is_fixed(6));

  const Policy policy{r.state.ac, r.state.obs_norm, o.action};
  auto score = [&](const std::vector<double>& deg) {
    std::vector<double> rad;
    for (double d : deg) rad.push_back(wrap_two_pi(deg_to_rad(d)));
    std::unique_ptr<Environment> env = nav.make_env(rad);
    return evaluate(*env, deterministic_policy(policy), 16, 7).summary;
  };
  const TaskSummary nominal = score({0, 0, 0});
  const TaskSummary zero = [&] {
    std::unique_ptr<Environment> env = nav.make_env();
    return evaluate(*env, zero_actions(), 16, 7).summary;
  }();
  const TaskSummary random = [&] {
    std::unique_ptr<Environment> env = nav.make_env();
    return evaluate(*env, random_actions(2, 7), 16, 7).summary;
  }();
  INFO("trained " << nominal.mean_return << " (success " << nominal["success_rate"] << "), zero " << zero.mean_return
                  << ", random " << random.mean_return << " (success " << random["success_rate"] << ")");
  CHECK(nominal.mean_return > 8.0);
  CHECK(nominal["success_rate"] > 0.6);
  CHECK(nominal.mean_return > zero.mean_return + 8.0);
  CHECK(nominal["success_rate"] > random["success_rate"] + 0.4);

  // Learned on the planar kernel (the planar default), the controller does as
  // well on Simbody: the same 16 episodes return the same within the seed
  // spread (two standard errors of the difference).
  REQUIRE(nav.model->engine() == SimEngine::planar_kernel);
  Project on_simbody = nav.project;
  on_simbody.sim.engine = SimEngine::simbody;
  const NavigationProblem reference = navigation_problem(on_simbody, test::shipped_scales());
  std::unique_ptr<Environment> kernel_env = nav.make_env(), simbody_env = reference.make_env();
  const Evaluation on_kernel = evaluate(*kernel_env, deterministic_policy(policy), 16, 7);
  const Evaluation on_reference = evaluate(*simbody_env, deterministic_policy(policy), 16, 7);
  const EngineCheck check = engine_check(on_kernel, "planar_kernel", on_reference, "simbody");
  INFO("kernel " << on_kernel.summary.mean_return << " +- " << on_kernel.return_standard_error() << ", Simbody "
                 << on_reference.summary.mean_return << " +- " << on_reference.return_standard_error());
  CHECK(on_kernel.summary.mean_return == nominal.mean_return);
  CHECK(check.agree);
  CHECK(on_reference.summary.mean_return > 8.0);

  const std::vector<std::vector<double>> nearby = {{10, 0, 0},   {15, 0, 0},   {0, 0, 15},
                                                   {15, 15, 15}, {-15, 15, -15}, {-15, -15, -15}};
  double sum = 0.0;
  for (const auto& d : nearby) {
    const double ret = score(d).mean_return;
    INFO("design " << d[0] << "/" << d[1] << "/" << d[2] << " deg: return " << ret << " of " << nominal.mean_return);
    CHECK(ret >= 0.25 * nominal.mean_return);
    sum += ret;
  }
  CHECK(sum / static_cast<double>(nearby.size()) >= 0.5 * nominal.mean_return);
}
