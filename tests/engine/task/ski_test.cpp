#include <catch2/catch.hpp>

#include <cmath>

#include "engine/io/data_dir.h"
#include "engine/parsing/project_reader.h"
#include "engine/problem/navigation_problem.h"
#include "engine/task/observation_layout.h"
#include "test_paths.h"

using namespace squama;

namespace {

const ScaleLibrary& scales() {
  static ScaleLibrary s = ScaleLibrary::load(default_scales_dir());
  return s;
}

Project ski_project() { return read_project(test::project_path("ski.toml").string(), scales()); }

struct Episode {
  double return_ = 0.0;
  int steps = 0;
  Vec2 start, head;
  TaskSummary summary;
};

// One episode of `p` under a constant action (per joint, in [-1, 1]) with the
// boards' design orientations [deg].
Episode run(const Project& p, double board_deg, std::vector<double> action) {
  NavigationProblem problem = navigation_problem(p, scales());
  const double d = board_deg * M_PI / 180.0;
  auto env = problem.make_env({0.0, d, d});
  Rng rng(1);
  env->reset(rng);
  Episode e;
  e.start = dynamic_cast<const Ski&>(*env).head();
  for (;;) {
    const StepResult r = env->step(action.data(), rng);
    e.return_ += r.reward;
    ++e.steps;
    if (r.done()) break;
  }
  e.head = dynamic_cast<const Ski&>(*env).head();
  e.summary = env->summarize({env->metrics()}, {e.return_});
  return e;
}

}  // namespace

TEST_CASE("ski: the body rides on its legs clear of the snow, the boards carry its weight at the static sinkage") {
  Project p = ski_project();
  p.terrain = Terrain{};  // flat, so heights are exact
  SimModel model(p, scales());
  Simulator sim(model);
  sim.run(1000);
  std::vector<double> z;
  sim.link_heights(z);
  const double sinkage = p.sim.contact_sinkage;
  // Boards 10 mm thick: centres at 5 mm less the sinkage of the robot's whole
  // weight (sized on their own 40 g alone they would sink 4.75 times as far).
  CHECK(z[1] == Approx(0.005 - sinkage).margin(0.1 * sinkage));
  CHECK(z[2] == Approx(0.005 - sinkage).margin(0.1 * sinkage));
  CHECK(z[0] == Approx(0.165 - sinkage).margin(0.1 * sinkage));  // hinges 160 mm under the body's centre
  std::vector<ContactForce3> f;
  sim.contact_forces_3d(f);
  double board_load = 0.0;
  for (size_t k = 0; k < f.size(); ++k) {
    if (model.contacts()[k].link == 0) CHECK(f[k].force[2] == 0.0);  // the body touches nothing
    else board_load += f[k].force[2];
  }
  CHECK(board_load == Approx(0.38 * p.sim.gravity).epsilon(0.01));
}

TEST_CASE("ski: boards whose easy axis points downhill run past the target, turned across, they hold") {
  const Project p = ski_project();
  const Episode straight = run(p, 0.0, {0.0, 0.0});
  CHECK(straight.summary["success_rate"] == 0.0);
  CHECK(straight.summary["overshoot_m"] > 1.0);
  CHECK(straight.summary["top_speed_m_s"] > 1.5);  // 20 deg, mu 0.2 along: ~1.5 m/s^2
  CHECK(straight.return_ < 0.0);                    // the overshoot costs more than the run earns
  const Episode across = run(p, 90.0, {0.0, 0.0});
  CHECK(across.summary["fall_rate"] == 0.0);
  // mu 1.0 > tan 20 deg: it holds, but for a creep of ~13 mm/s (the servos'
  // jitter on boards near the friction limit) against 11 m straight down.
  CHECK(norm(across.head - across.start) < 0.25);
  CHECK(across.steps == 80);         // the whole episode, no stop (far from the target)
}

TEST_CASE("ski: a snowplough (boards toed in) brakes the run") {
  const Project p = ski_project();
  // Left board at +y: toe in = turned clockwise (negative); the right one counter-clockwise.
  const Episode plough = run(p, 0.0, {-1.0, 1.0});
  const Episode straight = run(p, 0.0, {0.0, 0.0});
  CHECK(plough.summary["top_speed_m_s"] < 0.5 * straight.summary["top_speed_m_s"]);
  CHECK(plough.head.x - plough.start.x < 0.5 * (straight.head.x - straight.start.x));
}

TEST_CASE("ski: stopping within the stop radius ends the episode with the bonus and counts as success") {
  Project p = ski_project();
  p.terrain = Terrain{};
  p.task.ski.target = {0.05, 0.0};  // already within 0.15 m, at rest
  const Episode e = run(p, 0.0, {0.0, 0.0});
  CHECK(e.steps == 1);
  CHECK(e.summary["success_rate"] == 1.0);
  CHECK(e.summary["time_s"] == Approx(0.1));
  CHECK(e.return_ == Approx(p.task.ski.stop_bonus).margin(0.01));
}

TEST_CASE("ski: tipping over on a steep traverse is a fall that ends the episode with the penalty") {
  Project p = ski_project();
  // Sliding sideways on mu 1.0 the contact force leans 45 deg: past the 40 deg
  // at which the centre of mass stands inside the boards' outer edges.
  p.terrain.slope = 62.0 * M_PI / 180.0;
  p.terrain.downhill = M_PI / 2;  // falls toward the robot's left: a traverse
  p.terrain.relief = Relief::none;
  const Episode e = run(p, 0.0, {0.0, 0.0});
  CHECK(e.summary["fall_rate"] == 1.0);
  CHECK(e.steps < 40);
  CHECK(e.return_ < -0.5 * p.task.ski.fall_penalty);
  // On the shipped slope at rest (boards across, holding) nothing is a fall.
  CHECK(run(ski_project(), 90.0, {0.0, 0.0}).summary["fall_rate"] == 0.0);
}

TEST_CASE("ski: the observation is the documented layout, upright at the start, the terrain normal is the head's z") {
  Project p = ski_project();
  p.terrain.relief = Relief::none;  // the plain 20 deg slope: one normal everywhere
  NavigationProblem problem = navigation_problem(p, scales());
  auto env = problem.make_env();
  REQUIRE(env->observation_size() == observation_size(problem.project));
  REQUIRE(env->observation_size() == 2 * 3 + 2 * 2 + 6);
  Rng rng(1);
  env->reset(rng);
  std::vector<double> obs(env->observation_size());
  env->observe(obs.data());
  CHECK(obs[10] == Approx(1.2).margin(1e-6));  // target in the head frame
  CHECK(obs[11] == Approx(0.3).margin(1e-6));
  CHECK(obs[12] == Approx(0.0).margin(1e-9));  // at rest
  CHECK(std::abs(obs[14]) < 1e-6);             // tilted onto the slope's normal at the start
  CHECK(std::abs(obs[15]) < 1e-6);
  CHECK(dynamic_cast<const Ski&>(*env).tilt() < 1e-6);
}
