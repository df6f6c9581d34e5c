#include "engine/problem/navigation_problem.h"

#include <catch2/catch.hpp>

#include "engine/io/csv_table.h"
#include "engine/learn/policy_json.h"
#include "engine/task/point_navigation.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

NavigationProblem nav(const std::string& design = "") {
  return load_navigation_problem(test::project_path("three_link_nav.toml").string(), design,
                                 test::shipped_scales());
}

Policy policy_for(int observations, int actions) {
  ActorCritic ac = make_actor_critic(observations, actions, {8});
  Rng rng(1);
  init_actor_critic(ac, rng);
  ObsNormalizer n;
  n.stats = RunningMeanStd(observations);
  return {ac, n, {}};
}

}  // namespace

TEST_CASE("navigation problem: a design file is applied before the model is built") {
  const auto dir = test::temp_dir("nav_problem_design");
  write_file_atomic(dir / "d.json", "{\"orientation_deg\": [90, 0, 180]}");
  const NavigationProblem p = nav((dir / "d.json").string());
  CHECK(p.project.design.orientation[0] == Approx(kPi / 2));
  auto env = p.make_env();
  Rng rng(1);
  env->reset(rng);
  std::vector<double> obs(static_cast<size_t>(env->observation_size()));
  env->observe(obs.data());
  CHECK(obs[0] == Approx(0.0).margin(1e-12));  // cos 90 deg: the environment sees the file's design
  auto other = p.make_env({0.0, 0.0, 0.0});
  other->reset(rng);
  other->observe(obs.data());
  CHECK(obs[0] == Approx(1.0));
}

TEST_CASE("navigation problem: actions scale to the joint limits, the layout is the task's") {
  const NavigationProblem p = nav();
  const ActionScaling a = p.action_scaling();
  REQUIRE(a.scale.size() == p.project.joints.size());
  for (size_t j = 0; j < a.scale.size(); ++j) {
    CHECK(a.offset[j] + a.scale[j] == Approx(p.project.joints[j].upper));
    CHECK(a.offset[j] - a.scale[j] == Approx(p.project.joints[j].lower));
  }
  CHECK(p.observation_layout().size() == 5);
}

TEST_CASE(
    "navigation problem: an open-loop project or another robot's policy is a user error naming the "
    "file") {
  CHECK_THAT(test::error_of([] {
               load_navigation_problem(test::project_path("three_link_spin.toml").string(), "",
                                       test::shipped_scales());
             }),
             Catch::Contains("three_link_spin.toml: task.type: must be \"point_navigation\""));
  const NavigationProblem p = nav();
  CHECK_NOTHROW(navigation_policy_rule(policy_for(12, 2), p.project, "policy.json"));
  CHECK_THAT(
      test::error_of([&] { navigation_policy_rule(policy_for(16, 3), p.project, "other.json"); }),
      Catch::StartsWith("other.json: the policy has 16 observations and 3 actions;"));
}

TEST_CASE(
    "navigation problem: trajectory rows follow the header, one per step and one after reset") {
  const NavigationProblem p = nav();
  auto env = p.make_env();
  const auto& nav_env = dynamic_cast<const PointNavigation&>(*env);
  NavTrajectory t = nav_trajectory_header(p.project);
  Rng rng(2);
  env->reset(rng);
  t.record(0, -1, nav_env);
  const double zero[2] = {0.0, 0.0};
  env->step(zero, rng);
  t.record(0, 0, nav_env);
  const CsvTable csv = parse_csv(t.csv, "trajectory.csv");
  CHECK(csv.columns.size() == 9 + p.project.joints.size());
  REQUIRE(csv.rows.size() == 2);
  CHECK(csv.rows[0][csv.column("step")] == -1);
  CHECK(csv.rows[1][csv.column("t")] == Approx(0.5));  // one control step at 2 Hz
}
