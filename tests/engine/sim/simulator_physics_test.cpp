// Physical sanity of the simulator: passive motion only loses energy, a
// diverging simulation stops with a clear error, and a worker state is
// independent of other workers on the same model.
#include <catch2/catch.hpp>

#include <cmath>
#include <thread>

#include "engine/parsing/project_reader.h"
#include "engine/model/chain_robot.h"
#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;

TEST_CASE("simulator: with no actuation and initial velocities kinetic energy never increases") {
  ChainSpec spec;
  spec.links = 5;
  spec.kp = 0.0;
  spec.kd = 0.0;
  Project p = make_chain_robot(spec);
  p.task.type = TaskType::none;
  p.initial.all.velocity = {0.6, 0.3};
  p.initial.all.angular_velocity = 4.0;
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  double ke = sim.kinetic_energy();
  REQUIRE(ke > 0.01);
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    double next = sim.kinetic_energy();
    worst = std::max(worst, next - ke);
    ke = next;
  }
  INFO("largest increase " << worst << " J");
  CHECK(worst <= 1e-12);
  CHECK(ke < 1e-4);  // friction brought it (nearly) to rest within 3 s
}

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

TEST_CASE("simulator: simulators sharing one model, used in turn on one thread, do not disturb each other") {
  Project p = read_project(test::project_path("three_link_square_rearward.toml").string(), test::shipped_scales());
  SimModel model(p, test::shipped_scales());
  Simulator a(model), b(model);
  b.reset({1.0, 2.0, 3.0});
  RunSummary rb = run_open_loop(b, 1.0, 0.0).summary;
  RunSummary ra = run_open_loop(a, 1.0, 0.0).summary;
  Simulator c(model);
  RunSummary rc = run_open_loop(c, 1.0, 0.0).summary;
  CHECK(ra.final_com.x == rc.final_com.x);  // bit-identical
  CHECK(ra.final_com.y == rc.final_com.y);
  CHECK(rb.final_com.x != ra.final_com.x);
  a.reset();
  RunSummary again = run_open_loop(a, 1.0, 0.0).summary;
  CHECK(again.final_com.x == ra.final_com.x);
}

TEST_CASE("simulator: servos track a held reference within the joint limits") {
  Project p = read_project(test::project_path("three_link_square_rearward.toml").string(), test::shipped_scales());
  p.task.type = TaskType::none;
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  sim.set_targets({deg_to_rad(45), deg_to_rad(-170)});  // the second is clamped to -120 deg
  sim.run(2000);
  std::vector<double> q;
  sim.joint_angles(q);
  CHECK(q[0] == Approx(deg_to_rad(45)).margin(deg_to_rad(2)));
  CHECK(q[1] == Approx(deg_to_rad(-120)).margin(deg_to_rad(2)));
}

TEST_CASE("simulator: the planar mass matrix from link poses equals Simbody's") {
  ChainSpec spec;
  spec.links = 6;
  Project p = make_chain_robot(spec);
  p.links[2].mass = 0.3;
  p.links[4].width = 0.05;
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  Eigen::MatrixXd simbody, planar;
  for (int k = 0; k < 5; ++k) {
    sim.set_targets({0.9, -0.4, 1.2, -1.0, 0.5});
    sim.run(200);  // bent, moving configurations
    sim.mass_matrices(simbody, planar);
    REQUIRE(simbody.rows() == 3 + 5);
    CHECK((simbody - planar).cwiseAbs().maxCoeff() < 1e-12 * simbody.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("simulator: orientations can change between runs of one simulator") {
  Project p = test::shipped_project("three_link_square_rearward.toml");
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  RunSummary first = run_open_loop(sim, 1.0, 0.0).summary;
  sim.reset({3.14159, 3.14159, 3.14159});  // scales now point forward
  RunSummary flipped = run_open_loop(sim, 1.0, 0.0).summary;
  CHECK(first.forward_distance > 0.05);
  CHECK(flipped.forward_distance < 0.0);
  sim.reset({0.0, 0.0, 0.0});
  CHECK(run_open_loop(sim, 1.0, 0.0).summary.final_com.x == first.final_com.x);
}

TEST_CASE("simulator: two threads with a model each reproduce the serial run bit for bit") {
  // Simbody 3.7 cannot realize one System from two threads at once (its force
  // subsystem keeps one task object for realize(Dynamics)): a worker owns its
  // SimModel; the Project and scale library are what is shared, read-only.
  Project p = test::shipped_project("three_link_square_rearward.toml");
  SimModel serial_model(p, test::shipped_scales());
  Simulator serial_sim(serial_model);
  RunSummary serial = run_open_loop(serial_sim, 1.0, 0.0).summary;
  RunSummary results[2];
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      SimModel model(p, test::shipped_scales());
      Simulator sim(model);
      results[t] = run_open_loop(sim, 1.0, 0.0).summary;
    });
  for (auto& th : threads) th.join();
  for (const RunSummary& r : results) {
    CHECK(r.final_com.x == serial.final_com.x);
    CHECK(r.final_com.y == serial.final_com.y);
  }
}
