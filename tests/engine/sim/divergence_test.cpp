// sim/divergence: a run that blows up stops with a message naming the time,
// the link and what to try; non-finite commands and designs are refused first.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/model/chain_robot.h"
#include "engine/sim/simulator.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("simulator: a diverging simulation stops with an error naming the time and link") {
  ChainSpec spec;
  spec.links = 3;
  Project p = make_chain_robot(spec);
  p.initial.all.velocity = {80.0, 0.0};  // beyond simulation.max_speed = 50 m/s
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  try {
    sim.step();
    FAIL("expected SimulationDiverged");
  } catch (const SimulationDiverged& e) {
    std::string what = e.what();
    CHECK(what.find("simulation diverged at t = 0.0010 s") != std::string::npos);
    CHECK(what.find("link 'link") != std::string::npos);
    CHECK(what.find("simulation.max_speed") != std::string::npos);
  }
}

TEST_CASE("simulator: a non-finite state stops the run naming the link") {
  ChainSpec spec;
  spec.links = 3;
  Project p = make_chain_robot(spec);
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  CHECK_THROWS_WITH(sim.set_targets({1.0, std::nan("")}), "servo target for joint 'joint1' is not finite (nan)");
  CHECK_THROWS_WITH(sim.reset({0.0, 0.0, std::nan("")}), Catch::Contains("orientation of link 'link2' is not finite"));
  CHECK_THROWS_WITH(sim.reset({0.0, 0.0}), Catch::Contains("one orientation per link (3), got 2"));
  // A NaN initial velocity (the reader rejects one; a program may not) enters
  // the root's coordinates at the first step: the first link is named.
  Project bad = p;
  bad.initial.all.velocity.x = std::nan("");
  SimModel bad_model(bad, test::shipped_scales());
  Simulator poisoned(bad_model);
  poisoned.set_targets({1.0, -1.0});
  CHECK_THROWS_WITH(poisoned.run(10), Catch::Contains("simulation diverged at t = 0.00") &&
                                          Catch::Contains("link 'link0'") && Catch::Contains("non-finite"));
}
