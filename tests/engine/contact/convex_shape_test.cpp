// Convex shapes in their body frame: a box's corners run counter-clockwise
// with outward normals, and the bound covers every vertex.
#include "engine/contact/convex_shape.h"

#include <catch2/catch.hpp>

using namespace squama;

TEST_CASE("convex shape: a turned, offset box has CCW corners, outward unit normals and a covering bound") {
  const ConvexShape s = box_shape({0.05, 0.02}, {0.1, -0.03}, 0.7);
  REQUIRE(s.vertices.size() == 4);
  REQUIRE(s.normals.size() == 4);
  for (size_t i = 0; i < 4; ++i) {
    const Vec2 a = s.vertices[i], b = s.vertices[(i + 1) % 4], c = s.vertices[(i + 2) % 4];
    CHECK(cross(b - a, c - b) > 0);                    // counter-clockwise
    CHECK(norm(s.normals[i]) == Approx(1.0));
    CHECK(dot(s.normals[i], b - a) == Approx(0.0).margin(1e-12));  // normal to its edge
    CHECK(dot(s.normals[i], a - Vec2{0.1, -0.03}) > 0);            // pointing out of the centre
    CHECK(norm(a) <= s.bound + 1e-15);
  }
  CHECK_FALSE(s.segment());
  CHECK(segment_shape({0, 0}, {1, 0}).segment());
  const Pose2 x = pose2({1, 2}, M_PI / 2);
  CHECK(x.apply({1, 0}).x == Approx(1.0));
  CHECK(x.apply({1, 0}).y == Approx(3.0));
}
