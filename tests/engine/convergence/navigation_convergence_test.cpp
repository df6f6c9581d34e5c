// A closed-loop case for the step-size check: the shipped I-robot controller
// (projects/policies/, the one the maze runs) drives its co-designed robot to
// seeded random targets. The policy sees the state, so a step-size error feeds
// back through its actions.
//
// Past the first arrival the comparison has no meaning: a target reached one
// control step apart moves the next target at different times, and the two
// runs part (seed 3: 2 cm apart at the first arrival, 41 cm after 20 s). Over
// whole 32 s episodes the policy is indifferent to the step: seeds 1-8 reach
// 58 targets at 1 ms, 54 at 2 ms, 53 at 4 ms and 52 at 0.125 ms. So the check
// is the path to the first target, the one leg both runs share.
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

#include "engine/io/data_dir.h"
#include "engine/problem/navigation_problem.h"
#include "engine/util/angles.h"
#include "test_paths.h"

using namespace squama;

namespace {

struct Leg {
  std::vector<Vec2> head;       // the head link's centre after each control step
  std::vector<double> heading;  // its unwrapped rotation since the reset [rad]
  int first_arrival = -1;       // the control step that reached the first target
  double body_length = 0.0;
};

// One episode at `time_step`, until the first target is reached (at most
// `max_steps` control steps).
Leg first_leg(double time_step, std::uint64_t seed, int max_steps) {
  static const ScaleLibrary scales = ScaleLibrary::load(default_scales_dir());
  const std::string policies = test::project_path("policies").string();
  NavigationProblem loaded =
      load_navigation_problem(test::project_path("robot_i_nav.toml").string(),
                              policies + "/robot_i_nav_design.json", scales);
  Project p = loaded.project;
  p.sim.time_step = time_step;
  NavigationProblem problem = navigation_problem(std::move(p), scales);
  const std::string policy_file = policies + "/robot_i_nav_policy.json";
  const ActionRule rule =
      navigation_policy_rule(load_policy(policy_file), problem.project, policy_file);
  std::unique_ptr<Environment> owned = problem.make_env();
  auto& nav = static_cast<PointNavigation&>(*owned);
  Rng rng(seed);
  nav.reset(rng);
  Leg leg;
  leg.body_length = nav.body_length();
  std::vector<LinkPose> poses;
  nav.simulator().link_poses(poses);
  double theta = poses[0].theta, heading = 0.0;
  std::vector<double> obs(nav.observation_size()), action(nav.action_size());
  for (int k = 0; k < max_steps && leg.first_arrival < 0; ++k) {
    nav.observe(obs.data());
    rule(obs.data(), action.data());
    nav.begin_step(action.data());
    for (int i = 0; i < nav.steps_per_control(); ++i) {
      nav.advance();
      nav.simulator().link_poses(poses);
      heading += wrap_pi(poses[0].theta - theta);
      theta = poses[0].theta;
    }
    nav.finish_step(rng);
    leg.head.push_back(nav.head());
    leg.heading.push_back(heading);
    if (nav.waypoints_reached() > 0) leg.first_arrival = k;
  }
  return leg;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

// Measured (seeds 1-8, against 0.125 ms): the median head gap at the first
// arrival in body lengths, and the median heading gap there:
//   0.5 ms  0.44% / 1.3 deg    1 ms  1.98% / 2.9 deg
//   2 ms    4.5%  / 5.0 deg    4 ms  6.5%  / 9.3 deg
// The bounds sit between the default step and twice it. The default 1 ms
// meets the throughput issue's 2% displacement goal and misses its 2 deg
// heading goal, as the square-wave robot does (simulator_convergence_test);
// 0.5 ms meets both. The first arrival falls on the same control step, or one
// apart, in 7 of 8 seeds at 1 and 2 ms (5 at 4 ms); in the eighth (seed 2) the
// 1 ms run misses the target that the fine run reaches at step 14.
TEST_CASE(
    "simulator: under the shipped trained policy, the default step follows an 8x smaller step's "
    "path to the first target") {
  const double h = 0.001;
  const int max_steps = 24;  // 12 s at 2 Hz
  std::vector<double> gaps, headings;
  int same_arrival = 0;
  std::ostringstream log;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Leg coarse = first_leg(h, seed, max_steps), fine = first_leg(h / 8, seed, max_steps);
    const int k = int(std::min(coarse.head.size(), fine.head.size())) - 1;
    gaps.push_back(norm(coarse.head[k] - fine.head[k]) / fine.body_length);
    headings.push_back(rad_to_deg(std::abs(coarse.heading[k] - fine.heading[k])));
    same_arrival += coarse.first_arrival >= 0 && fine.first_arrival >= 0 &&
                    std::abs(coarse.first_arrival - fine.first_arrival) <= 1;
    log << "seed " << seed << ": first arrival at control step " << coarse.first_arrival << " vs "
        << fine.first_arrival << "; at step " << k << " the heads are " << 100 * gaps.back()
        << "% of a body length apart, headings " << headings.back() << " deg\n";
  }
  INFO(log.str());
  CHECK(same_arrival >= 6);
  CHECK(median(gaps) < 0.03);
  CHECK(median(headings) < 4.0);
}
