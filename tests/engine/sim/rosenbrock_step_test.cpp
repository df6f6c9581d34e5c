// sim/rosenbrock_step: ROS2 is second order where the friction is smooth
// (isotropic scales); implicit_step_test holds both integrators' servo
// tracking. Where it is not (anisotropic scales) is bench/accuracy_bench's concern.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/model/chain_robot.h"
#include "engine/sim/simulator.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

// A 5-link chain sliding passively on isotropic scales from a push, 0.2 s.
Vec2 slide(Integrator integrator, double h) {
  ChainSpec spec;
  spec.links = 5;
  spec.kp = 0.0;
  spec.kd = 0.0;
  spec.scale = "iso_0.2";
  Project p = make_chain_robot(spec);
  p.task.type = TaskType::none;
  p.initial.all.velocity = {0.3, 0.1};
  p.initial.all.angular_velocity = 1.0;
  p.sim.integrator = integrator;
  p.sim.time_step = h;
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  sim.run(std::lround(0.2 / h));
  return sim.center_of_mass();
}

}  // namespace

// Measured COM errors against ROS2 at 0.05 ms: ROS2 10.5e-6, 3.5e-6, 1.07e-6 m
// at 5, 2.5 and 1.25 ms (9.8x over two halvings); implicit Euler 250e-6,
// 125e-6, 62e-6 m (4x: first order). A first-order slip in either stage
// (a wrong stage weight, the setpoint or the mass matrix of the wrong stage)
// scores 4x.
TEST_CASE(
    "rosenbrock2: on smooth (isotropic) friction the error falls 4x per halved step, second "
    "order") {
  const Vec2 ref = slide(Integrator::rosenbrock2, 5e-5);
  double ros[3], euler[3];
  const double steps[3] = {0.005, 0.0025, 0.00125};
  for (int i = 0; i < 3; ++i) {
    ros[i] = norm(slide(Integrator::rosenbrock2, steps[i]) - ref);
    euler[i] = norm(slide(Integrator::implicit_euler, steps[i]) - ref);
    INFO("h = " << steps[i] << ": ROS2 " << ros[i] << " m, implicit Euler " << euler[i] << " m");
    CHECK(ros[i] < 0.1 * euler[i]);
  }
  INFO("ROS2 " << ros[0] << " -> " << ros[2] << " m; implicit Euler " << euler[0] << " -> "
               << euler[2] << " m");
  CHECK(ros[0] / ros[2] > 7.0);
  CHECK(euler[0] / euler[2] < 5.0);
}
