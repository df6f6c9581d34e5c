// The implicit friction term lets a link come to rest at large steps without
// the sign chatter an explicit friction force would show.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "engine/model/chain_robot.h"
#include "engine/sim/sim_model.h"
#include "engine/sim/simulator.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

struct Stop {
  double min_vx = 0.0;  // most negative velocity seen: overshoot past rest
  double final_speed = 0.0;
  double distance = 0.0;
};

Stop slide_to_rest(double time_step) {
  ChainSpec spec;
  spec.links = 1;
  spec.scale = "iso_1.0";
  Project p = make_chain_robot(spec);
  p.sim.time_step = time_step;
  p.initial.all.velocity = {0.3, 0.0};
  const SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  sim.reset({0.0});
  Stop s;
  std::vector<Vec2> v;
  std::vector<double> w;
  const Vec2 start = sim.center_of_mass();
  for (double t = 0; t < 0.1; t += time_step) {
    sim.step();
    sim.link_velocities(v, w);
    s.min_vx = std::min(s.min_vx, v[0].x);
  }
  s.final_speed = norm(v[0]);
  s.distance = sim.center_of_mass().x - start.x;
  return s;
}

}  // namespace

TEST_CASE("implicit friction: a sliding link stops without bouncing back, even at a 5 ms step") {
  // A step's friction impulse is mu g h: 9.8 mm/s at 1 ms, 49 mm/s at 5 ms (five times eps).
  // An explicit friction force reverses the velocity by up to that much at the last step.
  for (double h : {1e-3, 5e-3}) {
    INFO("time step " << h);
    const Stop s = slide_to_rest(h);
    CHECK(s.min_vx > -0.05 * 9.81 * h);
    CHECK(s.final_speed < 2e-3);
  }
  // Coulomb stopping distance v0^2 / (2 mu g) = 4.59 mm.
  CHECK(slide_to_rest(1e-3).distance == Approx(0.3 * 0.3 / (2 * 9.81)).epsilon(0.05));
  CHECK(slide_to_rest(5e-3).distance == Approx(0.3 * 0.3 / (2 * 9.81)).epsilon(0.2));
}
