// Planar contact between bodies: links stop at walls without tunnelling at any
// speed up to simulation.max_speed, resting contacts stay at rest, a push
// passes momentum on, contact never adds energy, and links of one robot touch
// each other (except across a joint).
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "engine/contact/collide.h"
#include "engine/parsing/project_reader.h"
#include "engine/sim/simulator.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

// One 0.1 x 0.05 m, 0.12 kg link (LX-16A scale) as a [[link]] table.
std::string lx16a_link(const std::string& name, const std::string& scale, bool standalone) {
  return fmt::format(
      "[[link]]\nname = \"{}\"\nlength = 0.1\nwidth = 0.05\nmass = 0.12\nscale = \"{}\"\n{}", name,
      scale, standalone ? "standalone = true\n" : "");
}

// One 0.1 x 0.05 m, 0.12 kg link (LX-16A scale) moving along +x at `speed`
// toward an obstacle whose near face is at x = 0.3, its leading corner 3 cm
// plus three steps' travel away (so the wall is not already within the
// first step's reach).
Project box_at_wall(double speed, double heading_deg, const std::string& obstacle) {
  const double a = deg_to_rad(heading_deg);
  const double reach = 0.05 * std::abs(std::cos(a)) + 0.025 * std::abs(std::sin(a));
  const double x0 = 0.3 - 0.03 - 3 * 0.001 * speed - reach;
  const std::string wall = obstacle == "segment"
                               ? "shape = \"segment\"\nfrom = [0.3, -1.0]\nto = [0.3, 1.0]\n"
                               : "shape = \"box\"\ncenter = [0.31, 0.0]\nsize = [0.02, 2.0]\n";
  return read_project_text(
      fmt::format(R"(
{}
[initial]
position = [{}, 0.0]
heading_deg = {}
velocity = [{}, 0.0]

[[world.obstacle]]
{}
)",
                  lx16a_link("box", "iso_0.2", false), x0, heading_deg, speed, wall),
      "wall.toml", test::shipped_scales());
}

// The link's corners, world x, farthest first.
double leading_x(const Project& p, const LinkPose& pose) {
  double most = -1e9;
  for (double sx : {-0.5, 0.5})
    for (double sy : {-0.5, 0.5})
      most = std::max(most, pose.to_world({sx * p.links[0].length, sy * p.links[0].width}).x);
  return most;
}

// Steps until a contact has come and gone; returns the steps taken.
int step_through_contact(Simulator& sim) {
  std::vector<BodyContactForce> contacts;
  int touching = 0, steps = 0;
  for (; steps < 200; ++steps) {
    sim.step();
    sim.body_contacts(contacts);
    if (!contacts.empty())
      ++touching;
    else if (touching > 0)
      break;
  }
  REQUIRE(touching > 0);
  return steps;
}

}  // namespace

TEST_CASE(
    "body contact: a box driven into a wall stops on the near side at any speed up to max_speed") {
  const double speed = GENERATE(0.5, 2.0, 10.0, 25.0, 49.0);
  const double heading = GENERATE(0.0, 30.0);
  const std::string obstacle = GENERATE(as<std::string>{}, "box", "segment");
  INFO(fmt::format("{} m/s, heading {} deg, {} wall", speed, heading, obstacle));
  Project p = box_at_wall(speed, heading, obstacle);
  REQUIRE(p.sim.max_speed >= speed);
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  std::vector<LinkPose> pose;
  double deepest = -1.0;
  for (int i = 0; i < 1500; ++i) {
    sim.step();
    sim.link_poses(pose);
    deepest = std::max(deepest, leading_x(p, pose[0]) - 0.3);
  }
  // Never more than 5 mm past the face (the first step's penetration at 49
  // m/s is ~4 mm), and it ends on the near side, at rest.
  CHECK(deepest < 0.005);
  CHECK(deepest > -0.001);  // it did reach the wall
  CHECK(pose[0].x < 0.3);
  std::vector<Vec2> v;
  std::vector<double> w;
  sim.link_velocities(v, w);
  CHECK(norm(v[0]) < 0.5);
  // Without the wall it would have gone through (the test can fail).
  Project free = p;
  free.world.obstacles.clear();
  SimModel free_model(free, test::shipped_scales());
  Simulator free_sim(free_model);
  free_sim.run(1500);
  free_sim.link_poses(pose);
  CHECK(leading_x(free, pose[0]) > 0.31);
}

TEST_CASE(
    "body contact: a box driven into a wall comes to rest against it with sub-millimetre "
    "penetration") {
  Project p = box_at_wall(2.0, 0.0, "box");
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  sim.run(3000);
  std::vector<LinkPose> pose;
  sim.link_poses(pose);
  CHECK(sim.kinetic_energy() < 1e-9);
  CHECK(leading_x(p, pose[0]) < 0.3 + 1e-4);
}

TEST_CASE("body contact: two touching boxes at rest stay at rest") {
  Project p = read_project_text(R"(
)" + lx16a_link("a", "iso_0.2", true) +
                                    R"(
)" + lx16a_link("b", "iso_0.2", true) +
                                    R"(
[[initial.body]]
link = "a"
position = [0.0, 0.0]

[[initial.body]]
link = "b"
position = [0.1, 0.02]

[[world.obstacle]]
shape = "box"
center = [-0.06, 0.0]
size = [0.02, 0.5]
)",
                                "rest.toml", test::shipped_scales());
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  std::vector<LinkPose> start, end;
  sim.link_poses(start);
  sim.run(2000);
  sim.link_poses(end);
  for (int i = 0; i < 2; ++i) {
    CHECK(std::abs(end[i].x - start[i].x) < 1e-7);
    CHECK(std::abs(end[i].y - start[i].y) < 1e-7);
    CHECK(std::abs(end[i].theta - start[i].theta) < 1e-7);
  }
  CHECK(sim.kinetic_energy() < 1e-12);
}

TEST_CASE("body contact: a moving box pushes one of equal mass and passes its momentum on") {
  Project p = read_project_text(R"(
)" + lx16a_link("pusher", "iso_0.2", true) +
                                    R"(
)" + lx16a_link("object", "iso_0.2", true) +
                                    R"(
[[initial.body]]
link = "pusher"
position = [0.0, 0.0]
velocity = [1.0, 0.0]

[[initial.body]]
link = "object"
position = [0.12, 0.0]
)",
                                "push.toml", test::shipped_scales());
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  std::vector<Vec2> v;
  std::vector<double> w;
  // The ground's friction (0.2 g) takes its small share over the contact's steps.
  const int steps = step_through_contact(sim);
  sim.link_velocities(v, w);
  const double lost = 0.2 * 9.81 * p.sim.time_step * steps;  // friction, both boxes, upper bound
  INFO("after " << steps << " steps: pusher " << v[0].x << " m/s, object " << v[1].x << " m/s");
  CHECK(v[1].x > 0.45);  // the object moves on at least the inelastic share
  CHECK(v[0].x < 0.55);
  CHECK(v[0].x >= -0.01);  // the pusher does not bounce back
  CHECK(v[0].x + v[1].x <= 1.0);
  CHECK(v[0].x + v[1].x >= 1.0 - 2 * lost - 0.01);
  CHECK(std::abs(v[1].y) < 1e-6);
}

TEST_CASE("body contact: contact adds no energy (kinetic plus the penalty spring's never rises)") {
  const double speed = GENERATE(1.0, 10.0);
  const double heading = GENERATE(0.0, 20.0, 45.0);
  INFO(speed << " m/s, heading " << heading << " deg");
  Project p = box_at_wall(speed, heading, "box");
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  std::vector<BodyContactForce> contacts;
  auto energy = [&] {
    sim.body_contacts(contacts);
    double e = sim.kinetic_energy();
    for (const BodyContactForce& c : contacts)
      if (c.contact.separation < 0)
        e += 0.5 * p.world.contact_stiffness * c.contact.separation * c.contact.separation;
    return e;
  };
  double last = energy(), start = last, most_rise = 0.0;
  for (int i = 0; i < 800; ++i) {
    sim.step();
    const double e = energy();
    most_rise = std::max(most_rise, e - last);
    last = e;
  }
  CHECK(most_rise <= 1e-9 * start);
  CHECK(last < 0.5 * start);  // the bounce lost energy (and the ground took some)
}

TEST_CASE("body contact: a Y robot's legs no longer pass through each other") {
  const std::string text = R"(
)" + lx16a_link("body", "iso_0.8", false) +
                           R"(
[[link]]
name = "left"
length = 0.1
width = 0.03
mass = 0.12
scale = "iso_0.8"

[[link]]
name = "right"
length = 0.1
width = 0.03
mass = 0.12
scale = "iso_0.8"

[[joint]]
name = "left_hip"
parent = "body"
child = "left"
parent_anchor = [-0.05, 0.025]
child_anchor = [0.05, 0.0]
rest_angle_deg = -40
limits_deg = [-120, 120]

[[joint]]
name = "right_hip"
parent = "body"
child = "right"
parent_anchor = [-0.05, -0.025]
child_anchor = [0.05, 0.0]
rest_angle_deg = 40
limits_deg = [-120, 120]
)";
  auto closest = [&](bool self_collision) {
    Project p = read_project_text(text, "y.toml", test::shipped_scales());
    p.world.self_collision = self_collision;
    SimModel model(p, test::shipped_scales());
    Simulator sim(model);
    // Swing both legs across the body's axis, toward each other.
    sim.set_targets({deg_to_rad(30), deg_to_rad(-30)});
    std::vector<LinkPose> pose;
    ContactManifold m;
    double deepest = 0.0;
    const ConvexShape leg = box_shape({0.05, 0.015});
    for (int i = 0; i < 1000; ++i) {
      sim.step();
      sim.link_poses(pose);
      if (collide(leg, pose2(pose[1].origin(), pose[1].theta), leg,
                  pose2(pose[2].origin(), pose[2].theta), 0.0, m))
        for (int k = 0; k < m.count; ++k) deepest = std::min(deepest, m.separation[k]);
    }
    return deepest;
  };
  const double with = closest(true), without = closest(false);
  INFO("deepest overlap of the legs: " << -1e3 * with << " mm with self-collision, "
                                       << -1e3 * without << " mm without");
  CHECK(with > -0.001);
  CHECK(without < -0.01);
}

namespace {

// The pusher link of the momentum test and one [[world.object]] after it.
Project link_and_object(const std::string& object, double link_speed) {
  return read_project_text(fmt::format(R"(
{}
[initial]
velocity = [{}, 0.0]

[[world.object]]
{}
)",
                                       lx16a_link("pusher", "iso_0.2", false), link_speed, object),
                           "object.toml", test::shipped_scales());
}

}  // namespace

TEST_CASE(
    "objects: a pushed object slides v0^2 / (2 mu g) on the ground, as a link does (same friction "
    "law)") {
  const double mu = GENERATE(0.2, 0.5);
  Project p = link_and_object(
      fmt::format("name = \"cube\"\nshape = \"box\"\nsize = [0.06, 0.06]\nmass = 0.1\n"
                  "friction = {}\nposition = [1.0, 0.0]\nvelocity = [1.0, 0.0]\n",
                  mu),
      0.0);
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  sim.run(1500);
  std::vector<LinkPose> objects;
  sim.object_poses(objects);
  REQUIRE(objects.size() == 1);
  CHECK(objects[0].x - 1.0 == Approx(1.0 / (2 * mu * 9.81)).epsilon(0.02));
  CHECK(std::abs(objects[0].y) < 1e-9);
  CHECK(std::abs(objects[0].theta) < 1e-9);
}

TEST_CASE("objects: a link pushes an object of equal mass and passes its momentum on") {
  Project p = link_and_object(
      "name = \"box\"\nshape = \"box\"\nsize = [0.1, 0.05]\nmass = 0.12\nfriction = 0.2\nposition "
      "= [0.12, 0.0]\n",
      1.0);
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  const int steps = step_through_contact(sim);
  std::vector<Vec2> v;
  std::vector<double> w;
  sim.link_velocities(v, w);
  std::vector<LinkPose> before, after;
  sim.object_poses(before);
  sim.step();
  sim.object_poses(after);
  const double object_speed = (after[0].x - before[0].x) / p.sim.time_step;
  INFO("after " << steps << " steps: pusher " << v[0].x << " m/s, object " << object_speed
                << " m/s");
  CHECK(object_speed > 0.45);
  CHECK(v[0].x < 0.55);
  CHECK(v[0].x + object_speed <= 1.0);
  CHECK(v[0].x + object_speed >= 1.0 - 2 * 0.2 * 9.81 * p.sim.time_step * (steps + 1) - 0.01);
}

TEST_CASE(
    "objects: a capsule, a dumbbell and a box at rest against each other and a wall stay at rest") {
  Project p = read_project_text(R"(
)" + lx16a_link("robot", "iso_0.8", false) +
                                    R"(
[initial]
position = [-1.0, 0.0]

[[world.obstacle]]
shape = "segment"
from = [0.0, -1.0]
to = [0.0, 1.0]

[[world.object]]
name = "cube"
shape = "box"
size = [0.06, 0.06]
mass = 0.1
position = [0.03, 0.0]

[[world.object]]
name = "stick"
shape = "capsule"
length = 0.1
radius = 0.015
mass = 0.05
heading_deg = 90
position = [0.075, 0.0]

[[world.object]]
name = "dumbbell"
shape = "compound"
mass = 0.2
position = [0.3, 0.0]
[[world.object.part]]
shape = "capsule"
center = [-0.05, 0.0]
radius = 0.02
[[world.object.part]]
shape = "box"
size = [0.1, 0.01]
[[world.object.part]]
shape = "capsule"
center = [0.05, 0.0]
radius = 0.02
)",
                                "rest.toml", test::shipped_scales());
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  std::vector<LinkPose> start, end;
  sim.object_poses(start);
  REQUIRE(start.size() == 3);
  CHECK(start[2].x == Approx(0.3));  // the object's frame, not its centre of mass
  sim.run(1000);
  sim.object_poses(end);
  for (int k = 0; k < 3; ++k) {
    INFO("object " << k);
    CHECK(std::abs(end[k].x - start[k].x) < 1e-6);
    CHECK(std::abs(end[k].y - start[k].y) < 1e-6);
    CHECK(std::abs(end[k].theta - start[k].theta) < 1e-6);
  }
  CHECK(sim.kinetic_energy() < 1e-10);
}

TEST_CASE(
    "objects: the stepper's planar mass matrix matches Simbody's with objects in the system") {
  Project p = link_and_object(
      "name = \"l\"\nshape = \"compound\"\nmass = 0.3\nposition = [0.5, 0.2]\n"
      "heading_deg = 30\n[[world.object.part]]\nshape = \"box\"\nsize = [0.2, 0.02]\n"
      "[[world.object.part]]\nshape = \"capsule\"\ncenter = [0.1, 0.05]\nangle_deg = 90\n"
      "length = 0.1\nradius = 0.01\n",
      0.0);
  p.sim.engine = SimEngine::simbody;  // the Simbody stepper's (the kernel's: sim/kernel tests)
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  Eigen::MatrixXd simbody, planar;
  sim.mass_matrices(simbody, planar);
  REQUIRE(simbody.rows() == 6);
  CHECK((simbody - planar).norm() < 1e-12 * simbody.norm());
}

TEST_CASE(
    "objects: an object faster than simulation.max_speed stops the run with an error naming it") {
  Project p = link_and_object(
      "name = \"bullet\"\nsize = [0.02, 0.02]\nmass = 0.01\nposition = [1.0, 0.0]\n"
      "velocity = [60.0, 0.0]\n",
      0.0);
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  CHECK_THROWS_AS(sim.step(), SimulationDiverged);
  sim.reset();
  CHECK_THROWS_WITH(sim.step(), Catch::Contains("object 'bullet' reached"));
}
