#include <catch2/catch.hpp>

#include <cmath>

#include "engine/io/data_dir.h"
#include "engine/problem/navigation_problem.h"
#include "engine/task/observation_layout.h"
#include "test_paths.h"

using namespace squama;

namespace {

const ScaleLibrary& scales() {
  static ScaleLibrary s = ScaleLibrary::load(default_scales_dir());
  return s;
}

NavigationProblem push(const std::string& shape) {
  return load_navigation_problem(test::project_path("robot_s_push_" + shape + ".toml").string(), "",
                                 scales());
}

NavigationProblem with(Project p) { return navigation_problem(std::move(p), scales()); }

}  // namespace

TEST_CASE("delivery: the object starts at a seeded place ahead of the head, clear of the robot") {
  for (const char* shape : {"capsule", "cube", "dumbbell", "tshape", "tetris_z"}) {
    INFO(shape);
    NavigationProblem p = push(shape);
    auto env = p.make_env();
    auto& d = dynamic_cast<Delivery&>(*env);
    REQUIRE(env->observation_size() == observation_size(p.project));
    std::vector<double> obs(env->observation_size());
    const int object_block = 2 * 6 + 2 * 5;
    std::vector<Vec2> places;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      Rng rng(seed);
      env->reset(rng);
      env->observe(obs.data());
      const Vec2 local{obs[object_block], obs[object_block + 1]};  // the head starts at 0, heading 0
      CHECK(norm(local) >= 0.15 - 1e-9);
      CHECK(norm(local) <= 0.25 + 1e-9);
      CHECK(std::abs(std::atan2(local.y, local.x)) <= M_PI / 6 + 1e-9);
      CHECK(norm(d.object_position() - local) < 1e-9);
      CHECK(norm(d.zone() - Vec2{0.8, 0.0}) < 1e-12);
      CHECK(obs[object_block + 4] == Approx(0.8));
      places.push_back(local);
      Rng again(seed);
      env->reset(again);
      CHECK(norm(d.object_position() - local) == 0.0);  // a pure function of the seed
    }
    CHECK(norm(places[0] - places[1]) > 1e-3);
  }
}

TEST_CASE("delivery: the reward is the documented progress sum, an object in the zone ends the "
          "episode with the bonus") {
  NavigationProblem p = push("cube");
  auto env = p.make_env();
  auto& d = dynamic_cast<Delivery&>(*env);
  Rng rng(5);
  env->reset(rng);
  const double L = p.project.body_length();
  std::vector<double> obs(env->observation_size());
  auto head_to_object = [&] {
    env->observe(obs.data());
    return std::hypot(obs[22], obs[23]);
  };
  const double a0 = head_to_object(), z0 = norm(d.object_position() - d.zone());
  double total = 0.0;
  const double bend[5] = {1, -1, 1, -1, 1}, back[5] = {-1, 1, -1, 1, -1};
  for (int k = 0; k < 6; ++k) {
    const StepResult r = env->step(k % 2 ? bend : back, rng);
    REQUIRE_FALSE(r.done());
    total += r.reward;
  }
  const double a1 = head_to_object(), z1 = norm(d.object_position() - d.zone());
  CHECK(total == Approx((0.5 * (a0 - a1) + 1.0 * (z0 - z1)) / L).margin(1e-9));
  CHECK(env->metrics().sums[0] == 0.0);

  // A zone that covers the start: the first step delivers.
  Project q = p.project;
  q.task.delivery.zone_radius = 5.0;
  NavigationProblem big = with(q);
  auto e2 = big.make_env();
  Rng r2(5);
  e2->reset(r2);
  const double zero[5] = {0, 0, 0, 0, 0};
  const StepResult r = e2->step(zero, r2);
  CHECK(r.terminated);
  CHECK(r.reward == Approx(5.0).margin(0.05));
  const TaskSummary s = e2->summarize({e2->metrics()}, {r.reward});
  CHECK(s["success_rate"] == 1.0);
  CHECK(s["time_to_deliver_s"] == Approx(0.5));
  CHECK(s["final_distance_m"] < 5.0);
}

TEST_CASE("delivery: an undelivered episode counts its full length and its final distance") {
  NavigationProblem p = push("capsule");
  p.project.task.episode_seconds = 2.0;
  NavigationProblem q = with(p.project);
  auto env = q.make_env();
  Rng rng(9);
  env->reset(rng);
  const double zero[5] = {0, 0, 0, 0, 0};
  StepResult r;
  int steps = 0;
  while (!r.done()) {
    r = env->step(zero, rng);
    ++steps;
  }
  CHECK(steps == 4);
  CHECK(r.truncated);
  const TaskSummary s = env->summarize({env->metrics()}, {0.0});
  CHECK(s["success_rate"] == 0.0);
  CHECK(s["time_to_deliver_s"] == Approx(2.0));
  CHECK(s["final_distance_m"] == Approx(s["start_distance_m"]).margin(1e-3));  // nobody pushed it
}
