#include "engine/scene/scene.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace squama;
using namespace squama::scene;

TEST_CASE(
    "scene: bounds cover every primitive, rotated boxes by their corners, starting from the first "
    "point") {
  Scene s;
  CHECK(bounds_of(s).empty());
  s.boxes.push_back(
      {{10, 10}, std::acos(-1.0) / 4, {1, 1}, {}, {}, 1.5f});  // a diamond of half-diagonal sqrt 2
  Extent e = bounds_of(s);
  CHECK(e.min.x == Approx(10 - std::sqrt(2.0)));
  CHECK(e.max.y == Approx(10 + std::sqrt(2.0)));  // not stretched to the origin
  s.circles.push_back({{20, 10}, 0.5, {}, {}, 1.5f});
  s.arrows.push_back({{10, 5}, {12, 4}, {}, 2.0f, 9.0f});
  s.labels.push_back({{9, 13}, "t = 0", {}, Align::left, 13.0f});
  s.polylines.push_back({{{15, 2}, {16, 3}}, {}, 1.5f, false, {}});
  s.triangles.push_back({{11, 11}, {12, 12}, {11, 15}, {}});
  e = bounds_of(s);
  CHECK(e.min.x == Approx(10 - std::sqrt(2.0)));  // the diamond's left corner
  CHECK(e.max.x == Approx(20.5));
  CHECK(e.min.y == Approx(2.0));
  CHECK(e.max.y == Approx(15.0));
}

TEST_CASE("scene: append shifts every primitive and merges the extents") {
  Scene a, b;
  a.extent = {{0, 0}, {1, 1}};
  b.extent = {{0, 0}, {2, 1}};
  b.polylines.push_back({{{0, 0}, {1, 1}}, {}, 1.5f, false, {}});
  b.boxes.push_back({{1, 0}, 0.0, {0.5, 0.5}, {}, {}, 1.5f});
  b.circles.push_back({{0, 1}, 0.1, {}, {}, 1.5f});
  b.arrows.push_back({{0, 0}, {1, 0}, {}, 2.0f, 9.0f});
  b.labels.push_back({{2, 2}, "x", {}, Align::left, 13.0f});
  b.triangles.push_back({{0, 0}, {1, 0}, {0, 1}, {}});
  append(a, b, {3, -1});
  CHECK(a.polylines[0].points[1].x == 4.0);
  CHECK(a.boxes[0].center.y == -1.0);
  CHECK(a.circles[0].center.x == 3.0);
  CHECK(a.arrows[0].to.x == 4.0);
  CHECK(a.labels[0].at.y == 1.0);
  CHECK(a.triangles[0].c.y == 0.0);
  CHECK(a.extent.min.y == -1.0);
  CHECK(a.extent.max.x == 5.0);
  Scene empty;
  append(empty, b, {1, 1});
  CHECK(empty.extent.min.x == 1.0);  // an empty extent takes the appended one
}

TEST_CASE("scene: padding grows the extent by a fraction of its size on every side") {
  const Extent e = padded({{0, 0}, {10, 2}}, 0.1);
  CHECK(e.min.x == Approx(-1.0));
  CHECK(e.max.x == Approx(11.0));
  CHECK(e.min.y == Approx(-0.2));
  CHECK(e.max.y == Approx(2.2));
}
