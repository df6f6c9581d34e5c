// Contact points between convex shapes (Box2D's manifolds, in double at the
// edges): the separation, the normal's direction, speculative points within
// the margin, both sides of a segment, and precision far from the origin.
#include <catch2/catch.hpp>

#include "engine/contact/collide.h"

using namespace squama;

namespace {

const ConvexShape kLink = box_shape({0.05, 0.025});

}  // namespace

TEST_CASE("collide: two boxes overlapping by 1 mm give two points 1 mm deep, normal from A to B") {
  ContactManifold m;
  REQUIRE(collide(kLink, pose2({0, 0}, 0), kLink, pose2({0.099, 0.01}, 0), 0.0, m));
  CHECK(m.count == 2);
  CHECK(m.normal.x == Approx(1.0).margin(1e-6));
  CHECK(m.normal.y == Approx(0.0).margin(1e-6));
  for (int i = 0; i < m.count; ++i) {
    CHECK(m.separation[i] == Approx(-1e-3).margin(1e-7));
    CHECK(m.point[i].x == Approx(0.0495).margin(1e-6));  // midway between the faces
  }
  // Swapped, the normal turns round.
  REQUIRE(collide(kLink, pose2({0.099, 0.01}, 0), kLink, pose2({0, 0}, 0), 0.0, m));
  CHECK(m.normal.x == Approx(-1.0).margin(1e-6));
}

TEST_CASE("collide: a gap is reported only within the margin, with its positive separation") {
  ContactManifold m;
  CHECK_FALSE(collide(kLink, pose2({0, 0}, 0), kLink, pose2({0.105, 0}, 0), 0.001, m));
  REQUIRE(collide(kLink, pose2({0, 0}, 0), kLink, pose2({0.105, 0}, 0), 0.01, m));
  for (int i = 0; i < m.count; ++i) CHECK(m.separation[i] == Approx(0.005).margin(1e-7));
}

TEST_CASE("collide: a corner into a face gives one point at the corner's depth") {
  ContactManifold m;
  // Box B turned 45 deg: its corner reaches 0.025 * sqrt2 * ... along x.
  const double reach = (0.05 + 0.025) / std::sqrt(2.0);
  const double x = 0.05 + reach - 0.002;  // 2 mm deep
  REQUIRE(collide(kLink, pose2({0, 0}, 0), kLink, pose2({x, 0}, M_PI / 4), 0.0, m));
  REQUIRE(m.count == 1);
  CHECK(m.separation[0] == Approx(-0.002).margin(1e-6));
  CHECK(m.normal.x == Approx(1.0).margin(1e-6));
}

TEST_CASE("collide: a segment pushes a box out on the side the box is on") {
  const ConvexShape wall = segment_shape({0, -0.5}, {0, 0.5});
  ContactManifold m;
  for (double side : {1.0, -1.0}) {
    INFO("side " << side);
    REQUIRE(collide(wall, pose2({0, 0}, 0), kLink, pose2({side * 0.049, 0.1}, 0), 0.0, m));
    CHECK(m.normal.x == Approx(side).margin(1e-6));
    for (int i = 0; i < m.count; ++i) CHECK(m.separation[i] == Approx(-0.001).margin(1e-6));
    // The same pair the other way round: the normal points from the box to the wall.
    REQUIRE(collide(kLink, pose2({side * 0.049, 0.1}, 0), wall, pose2({0, 0}, 0), 0.0, m));
    CHECK(m.normal.x == Approx(-side).margin(1e-6));
    for (int i = 0; i < m.count; ++i) CHECK(m.separation[i] == Approx(-0.001).margin(1e-6));
  }
}

TEST_CASE("collide: far from the origin the separation keeps micrometre precision") {
  // Box2D computes in single precision; squama hands it the pair in A's frame.
  ContactManifold m;
  const Vec2 far{1234.5, -987.25};
  REQUIRE(collide(kLink, pose2(far, 0.3), kLink, pose2(far + rotate({0.1 - 2e-6, 0.0}, 0.3), 0.3),
                  0.0, m));
  for (int i = 0; i < m.count; ++i) CHECK(m.separation[i] == Approx(-2e-6).margin(5e-8));
  CHECK(m.normal.x == Approx(std::cos(0.3)).margin(1e-6));
}

TEST_CASE("collide: separated boxes and two segments give nothing") {
  ContactManifold m;
  CHECK_FALSE(collide(kLink, pose2({0, 0}, 0), kLink, pose2({0.3, 0}, 0), 0.01, m));
  const ConvexShape s = segment_shape({-0.1, 0}, {0.1, 0});
  CHECK_FALSE(collide(s, pose2({0, 0}, 0), s, pose2({0, 0}, 1.0), 0.01, m));
}
