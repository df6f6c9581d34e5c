// sim/implicit_step: the integrator. Passive motion only loses energy (the
// implicit friction and servo terms add none), and the implicit servo tracks a
// held reference within the joint limits.
#include <catch2/catch.hpp>

#include "engine/model/chain_robot.h"
#include "engine/model/enum_names.h"
#include "engine/parsing/project_reader.h"
#include "engine/sim/simulator.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

// While the robot slides, kinetic energy never increases. Near rest, where the
// regularized friction sticks (|v| ~ eps), the linearly implicit step can give
// back a few percent of an energy already below a microjoule: measured on
// Simbody under one-ulp changes of one link mass, up to 6.6e-9 J (at 1e-7 J),
// and 4.1e-11 J on the planar kernel. A friction with the wrong sign, or an
// explicit step, adds energy while sliding.
TEST_CASE("simulator: with no actuation and initial velocities kinetic energy never increases while sliding, on both engines") {
  for (SimEngine engine : {SimEngine::simbody, SimEngine::planar_kernel}) {
    INFO("engine " << name_of(sim_engine_names(), engine));
    ChainSpec spec;
    spec.links = 5;
    spec.kp = 0.0;
    spec.kd = 0.0;
    Project p = make_chain_robot(spec);
    p.task.type = TaskType::none;
    p.initial.all.velocity = {0.6, 0.3};
    p.initial.all.angular_velocity = 4.0;
    p.sim.engine = engine;
    SimModel model(p, test::shipped_scales());
    Simulator sim(model);
    double ke = sim.kinetic_energy();
    REQUIRE(ke > 0.01);
    double sliding = 0.0, near_rest = 0.0;
    for (int k = 0; k < 3000; ++k) {
      sim.step();
      const double next = sim.kinetic_energy();
      (ke > 1e-6 ? sliding : near_rest) = std::max(ke > 1e-6 ? sliding : near_rest, next - ke);
      ke = next;
    }
    INFO("largest increase: sliding " << sliding << " J, near rest " << near_rest << " J");
    CHECK(sliding <= 1e-12);
    CHECK(near_rest <= 1e-8);
    CHECK(ke < 1e-4);  // friction brought it (nearly) to rest within 3 s
  }
}

TEST_CASE("simulator: servos track a held reference within the joint limits, with either integrator") {
  Project p = read_project(test::project_path("three_link_square_rearward.toml").string(), test::shipped_scales());
  p.task.type = TaskType::none;
  const Integrator integrator = GENERATE(Integrator::implicit_euler, Integrator::rosenbrock2);
  p.sim.integrator = integrator;
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  sim.set_targets({deg_to_rad(45), deg_to_rad(-170)});  // the second is clamped to -120 deg
  sim.run(2000);
  std::vector<double> q;
  sim.joint_angles(q);
  CHECK(q[0] == Approx(deg_to_rad(45)).margin(deg_to_rad(2)));
  CHECK(q[1] == Approx(deg_to_rad(-120)).margin(deg_to_rad(2)));
}
