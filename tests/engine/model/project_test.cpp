#include "engine/model/project.h"

#include <catch2/catch.hpp>

#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("project: body length is the longest chain from the head, total length sums every link") {
  const Project i = test::shipped_project("robot_i_nav.toml");
  CHECK(i.body_length() == Approx(i.total_length()));  // a straight chain
  Project y = test::shipped_project("robot_y_nav.toml");
  CHECK(y.total_length() == Approx(0.6));
  CHECK(y.body_length() == Approx(0.4));  // head + body + one two-link arm, not both arms
  y.links[static_cast<size_t>(y.link_index("right_lower"))].length = 0.3;
  CHECK(y.body_length() == Approx(0.6));  // the longer arm now
}

TEST_CASE("project: names index links and joints, mass sums the links") {
  const Project p = test::shipped_project("three_link_nav.toml");
  CHECK(p.link_index(p.links[2].name) == 2);
  CHECK(p.link_index("nope") == -1);
  CHECK(p.joint_index(p.joints[1].name) == 1);
  CHECK(p.joint_index("nope") == -1);
  double mass = 0;
  for (const Link& l : p.links) mass += l.mass;
  CHECK(p.total_mass() == Approx(mass));
}

TEST_CASE("project: a single link is its own body length, no links, zero") {
  Project p;
  CHECK(p.body_length() == 0.0);
  p.links.push_back({"solo", 0.25, 0.05, 0.04, 0.1, "rearward", true, 0});
  CHECK(p.body_length() == 0.25);
}
