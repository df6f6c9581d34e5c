// Paper reproductions: Fig. 2 (isotropic friction cannot locomote), Fig. 4
// (maximal dissipation bends sliding boxes toward low friction), Sec. 8.2
// (rearward scales make the 3-link square-wave gait move forward). Each holds
// on both engines: Simbody and the planar kernel.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/friction/friction_law.h"
#include "engine/model/enum_names.h"
#include "engine/parsing/project_reader.h"
#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;

namespace {

constexpr SimEngine kEngines[] = {SimEngine::simbody, SimEngine::planar_kernel};

OpenLoopRun simulate(Project p, double seconds, SimEngine engine) {
  p.sim.engine = engine;
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  return run_open_loop(sim, seconds, 0.1);
}

// Reference for one box: a point mass under the same friction law, integrated
// independently of Simbody at a tenth of the step.
Vec2 point_mass_stop(const Project& p, int box, Vec2 v0, double seconds) {
  const Link& l = p.links[box];
  const FrictionPolygon& poly = test::shipped_scales().at(l.scale).polygon;
  FrictionLaw law{p.sim.friction_eps, p.sim.friction_temperature};
  const double dt = p.sim.time_step / 10;
  Vec2 x{0, 0}, v = v0;
  double c = std::cos(p.design.orientation[box]), s = std::sin(p.design.orientation[box]);
  for (long k = 0; k < std::lround(seconds / dt); ++k) {
    v = v + (dt / l.mass) * friction_force(poly, law, v, c, s, l.mass * p.sim.gravity);
    x = x + dt * v;
  }
  return x;
}

}  // namespace

TEST_CASE("paper Fig. 2: isotropic displacement is below 10% of both anisotropic ones") {
  for (SimEngine engine : kEngines) {
    INFO("engine " << name_of(sim_engine_names(), engine));
    double iso02 =
        simulate(test::shipped_project("fig2_iso_0.2.toml"), 10, engine).summary.com_displacement;
    double iso08 =
        simulate(test::shipped_project("fig2_iso_0.8.toml"), 10, engine).summary.com_displacement;
    double dir = simulate(test::shipped_project("fig2_directional.toml"), 10, engine)
                     .summary.com_displacement;
    double lr = simulate(test::shipped_project("fig2_left_right.toml"), 10, engine)
                    .summary.com_displacement;
    INFO("iso 0.2: " << iso02 << " iso 0.8: " << iso08 << " directional: " << dir
                     << " left-right: " << lr);
    double smaller = std::min(dir, lr);
    CHECK(iso02 < 0.1 * smaller);
    CHECK(iso08 < 0.1 * smaller);
    CHECK(dir > 0.1);  // real locomotion: a body length and more
  }
}

// Direction, not only magnitude: directional scales drive the robot forward
// (along its initial heading, +x), left-right scales to its left (+y).
// Scales flipped by 180 deg would drive it backward; turned by 90 deg, the
// wrong way sideways: both fail here.
// PINS (measured 2026-12-15, 1 ms steps, 10 s): directional forward 0.15168 m,
// left-right lateral +0.74941 m. A deliberate physics change that moves them
// updates these numbers (and README's) in the same commit.
TEST_CASE(
    "paper Fig. 2: directional scales move the robot forward, left-right scales to its left "
    "(pinned)") {
  for (SimEngine engine : kEngines) {
    INFO("engine " << name_of(sim_engine_names(), engine));
    const RunSummary dir =
        simulate(test::shipped_project("fig2_directional.toml"), 10, engine).summary;
    const RunSummary lr =
        simulate(test::shipped_project("fig2_left_right.toml"), 10, engine).summary;
    const Vec2 d = dir.final_com - dir.initial_com, l = lr.final_com - lr.initial_com;
    INFO("directional (" << d.x << ", " << d.y << ") m, left-right (" << l.x << ", " << l.y
                         << ") m");
    CHECK(d.x == Approx(0.15168).epsilon(0.01));
    CHECK(std::abs(d.y) < 0.1 * d.x);
    CHECK(l.y == Approx(0.74941).epsilon(0.01));
    CHECK(std::abs(l.x) < 0.05 * l.y);
  }
}

TEST_CASE("paper Fig. 4: pushed boxes follow maximal dissipation and bend toward low friction") {
  for (SimEngine engine : kEngines) {
    INFO("engine " << name_of(sim_engine_names(), engine));
    Project p = test::shipped_project("fig4_boxes.toml");
    const double seconds = 2.0;
    OpenLoopRun run = simulate(p, seconds, engine);
    const std::vector<LinkPose>& end = run.samples.back().links;
    for (int k = 0; k < 8; ++k) {
      const BodyInitial& init = p.initial.bodies[k];
      Vec2 moved = Vec2{end[k].x, end[k].y} - init.position;
      Vec2 expect = point_mass_stop(p, k, init.velocity, seconds);
      INFO("box " << k << " moved (" << moved.x << ", " << moved.y << ") point mass (" << expect.x
                  << ", " << expect.y << ")");
      CHECK(norm(moved - expect) < 0.002);   // m: the simulator applies the law exactly
      CHECK(std::abs(end[k].theta) < 1e-9);  // equal forces at both contacts: no spin
      double bend =
          wrap_pi(std::atan2(moved.y, moved.x) - std::atan2(init.velocity.y, init.velocity.x));
      if (k == 0 || k == 4) {
        CHECK(std::abs(moved.y) < 1e-9);  // pushed along the profile's symmetry axis: straight
      } else if (k == 1 || k == 7) {
        // 45 deg off the low-friction axis: the force is not opposite the velocity, the path
        // turns toward +x (clockwise for box 1, counter-clockwise for box 7) by > 10 deg.
        CHECK(bend * (k == 1 ? -1 : 1) > deg_to_rad(10));
      }
    }
    // Low friction along +x: the box pushed along +x slides 5x farther than the one along -x.
    CHECK(end[0].x - 1.0 == Approx(5 * (-1.0 - end[4].x)).epsilon(0.05));
  }
}

TEST_CASE("paper Sec. 8.2: rearward scales move the square-wave robot 5x farther than isotropic") {
  for (SimEngine engine : kEngines) {
    INFO("engine " << name_of(sim_engine_names(), engine));
    RunSummary rear =
        simulate(test::shipped_project("three_link_square_rearward.toml"), 10, engine).summary;
    RunSummary iso =
        simulate(test::shipped_project("three_link_square_iso.toml"), 10, engine).summary;
    INFO("rearward forward " << rear.forward_distance << " m, isotropic " << iso.forward_distance
                             << " m");
    CHECK(rear.forward_distance > 0.5);
    // PIN (measured 2026-12-15): 1.4786 m forward in 10 s (README); update deliberately.
    CHECK(rear.forward_distance == Approx(1.4786).epsilon(0.01));
    CHECK(rear.forward_distance > 5 * std::abs(iso.forward_distance));
    CHECK(rear.com_displacement > 5 * iso.com_displacement);
  }
}
