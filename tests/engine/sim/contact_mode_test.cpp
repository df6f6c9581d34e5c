// Contact mode: 3D free bodies on penalty ground contacts carry the same
// anisotropic friction, with the normal force from the contact.
#include <catch2/catch.hpp>

#include "engine/parsing/project_reader.h"
#include "engine/task/open_loop_run.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;

TEST_CASE("contact mode: a robot at rest stays at rest at the static sinkage") {
  Project p = test::shipped_project("three_link_square_contact.toml");
  p.task.type = TaskType::none;
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  Vec2 start = sim.center_of_mass();
  sim.run(1000);
  std::vector<double> z;
  sim.link_heights(z);
  for (double h : z) CHECK(h == Approx(0.01 - p.sim.contact_sinkage).margin(2e-5));
  CHECK(sim.kinetic_energy() < 1e-8);
  CHECK(norm(sim.center_of_mass() - start) < 1e-6);
}

TEST_CASE("contact mode: a box pushed along its low-friction axis slides v0^2/(2 mu g)") {
  Project p = test::shipped_project("fig4_boxes.toml");
  p.sim.mode = SimMode::contact;
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  sim.run(2000);
  std::vector<LinkPose> pose;
  sim.link_poses(pose);
  CHECK(pose[0].x - 1.0 == Approx(1.0 / (2 * 0.2 * 9.81)).epsilon(0.03));
  CHECK(-1.0 - pose[4].x == Approx(1.0 / (2 * 1.0 * 9.81)).epsilon(0.05));
  CHECK(std::abs(pose[0].y) < 1e-6);
}

TEST_CASE("contact mode: the square-wave gait converges and agrees with the planar model") {
  Project p = test::shipped_project("three_link_square_contact.toml");
  auto displacement = [&](double dt) {
    Project q = p;
    q.sim.time_step = dt;
    SimModel model(q, test::shipped_scales());
    Simulator sim(model);
    return run_open_loop(sim, 10.0, 0.0).summary.com_displacement;
  };
  double coarse = displacement(p.sim.time_step), fine = displacement(p.sim.time_step / 8);
  SimModel planar_model(test::shipped_project("three_link_square_rearward.toml"), test::shipped_scales());
  Simulator planar(planar_model);
  double flat = run_open_loop(planar, 10.0, 0.0).summary.com_displacement;
  INFO("contact " << coarse << " m, contact at dt/8 " << fine << " m, planar " << flat << " m");
  CHECK(std::abs(coarse - fine) <= 0.02 * fine);
  // Different contact models (4 corners vs 2 axial points): same gait, within 15%.
  CHECK(coarse == Approx(flat).epsilon(0.15));
}
