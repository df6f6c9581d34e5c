#include "engine/sim/sim_model.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "engine/model/chain_robot.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("sim model: planar contacts are each link's two Gauss points, half its weight each") {
  const Project p = test::shipped_project("robot_y_nav.toml");
  const SimModel m(p, test::shipped_scales());
  REQUIRE(m.contacts().size() == 2 * p.links.size());
  double weight = 0.0;
  for (const ContactPoint& c : m.contacts()) {
    const Link& l = p.links[static_cast<size_t>(c.link)];
    CHECK(std::abs(c.local.x) == Approx(l.length / (2.0 * std::sqrt(3.0))));
    CHECK(c.local.y == 0.0);
    CHECK(c.fn == Approx(0.5 * l.mass * p.sim.gravity));
    weight += c.fn;
  }
  CHECK(weight == Approx(p.total_mass() * p.sim.gravity));
  CHECK(m.steps_per_control() == 500);  // 1 ms physics, 2 Hz control
  CHECK_FALSE(m.contact_mode());
}

TEST_CASE(
    "sim model: contact mode puts four penalty contacts under each link that sink by the set "
    "depth") {
  const Project p = test::shipped_project("three_link_square_contact.toml");
  const SimModel m(p, test::shipped_scales());
  REQUIRE(m.contact_mode());
  REQUIRE(m.contacts().size() == 4 * p.links.size());
  for (const ContactPoint& c : m.contacts()) {
    const Link& l = p.links[static_cast<size_t>(c.link)];
    CHECK(c.z == Approx(-0.5 * l.height));  // the bottom face
    CHECK(std::abs(c.local.y) == Approx(0.5 * l.width));
    CHECK(c.fn / c.stiffness ==
          Approx(p.sim.contact_sinkage));  // static sinkage under a quarter of the weight
    const double share = c.fn / p.sim.gravity;
    CHECK(c.damping / (2.0 * std::sqrt(c.stiffness * share)) ==
          Approx(p.sim.contact_damping_ratio));
  }
}

TEST_CASE("sim model: per-link friction polygons and servo gains come from the project") {
  ChainSpec spec;
  spec.links = 3;
  spec.scale = "iso_0.2";
  spec.kp = 7.5;
  const Project p = make_chain_robot(spec);
  const SimModel m(p, test::shipped_scales());
  CHECK(m.link_count() == 3);
  CHECK(m.joint_count() == 2);
  CHECK(m.servo(1).kp == 7.5);
  CHECK(m.friction_law().eps == p.sim.friction_eps);
  CHECK(m.polygon(0).count > 0);
}

TEST_CASE(
    "sim model: a friction temperature too large for a scale to stay dissipative is a user error") {
  Project p = make_chain_robot({});
  p.sim.friction_temperature = 10.0;
  CHECK_THAT(
      test::error_of([&] { SimModel m(p, test::shipped_scales()); }),
      Catch::Contains(
          "simulation.friction_temperature: 10.000000 is too large for scale 'directional'"));
}
