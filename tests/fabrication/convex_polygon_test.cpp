#include "fabrication/convex_polygon.h"

#include <catch2/catch.hpp>

#include "fabrication/keyed_outline.h"
#include "fabrication/polygon_triangulation.h"

using namespace squama;
using namespace squama::fab;

namespace {

std::vector<Vec2> square(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

}  // namespace

TEST_CASE("convex polygon: clipping, insetting and intersecting keep the expected area") {
  const std::vector<Vec2> sq = square(0, 0, 4, 2);
  CHECK(polygon_area(clip_half_plane(sq, {1, 0}, {1, 0})) == Approx(2.0));         // x <= 1
  CHECK(polygon_area(clip_half_plane(sq, {1, 1}, {-1, 1})) == Approx(8.0 - 2.0));  // y <= x
  CHECK(clip_half_plane(sq, {-1, 0}, {1, 0}).empty());
  CHECK(polygon_area(inset_convex(sq, 0.5)) == Approx(3.0 * 1.0));
  CHECK(inset_convex(sq, 1.5).empty());
  CHECK(polygon_area(intersect_convex(sq, square(3, 1, 6, 5))) == Approx(1.0));
  CHECK(intersect_convex(sq, square(5, 0, 6, 1)).empty());
}

TEST_CASE(
    "convex polygon: the hull drops inner and collinear points, simplifying drops micro-edges") {
  const std::vector<Vec2> h = convex_hull({{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}});
  CHECK(h.size() == 4);
  CHECK(polygon_area(h) == Approx(4.0));
  const std::vector<Vec2> s = drop_collinear({{0, 0}, {1, 0}, {1, 1e-9}, {1, 1}, {0, 1}}, 1e-6);
  CHECK(s.size() == 4);
}

TEST_CASE(
    "convex polygon: the union of a plate and a servo seat crossing its end is one simple outline, "
    "a T that triangulates without slivers") {
  // A 20 mm link and a 29.6 mm wide seat sticking out of its -x end (mm).
  const std::vector<Vec2> link = square(-50, -10, 50, 10), seat = square(-64.8, -14.8, -14.5, 14.8);
  const std::vector<Vec2> u = union_of_convex({link, seat});
  CHECK(u.size() == 8);
  CHECK(polygon_area(u) == Approx(100 * 20 + 50.3 * 29.6 - 35.5 * 20));
  for (const auto& t : triangulate_polygon(u)) {
    const double a = 0.5 * cross(u[t[1]] - u[t[0]], u[t[2]] - u[t[0]]);
    CHECK(a > 1.0);  // mm^2: no zero-area triangle along the seat's straight far edge
  }
  // Two pieces meeting along an edge: the seam goes, the outline is the 2 x 1 rectangle.
  const std::vector<Vec2> two = union_of_convex({square(0, 0, 1, 1), square(1, 0, 2, 1)});
  CHECK(two.size() == 4);
  CHECK(polygon_area(two) == Approx(2.0));
  // Two pieces sharing part of an outer edge keep it once.
  const std::vector<Vec2> step = union_of_convex({square(0, 0, 2, 1), square(1, 0, 3, 2)});
  CHECK(polygon_area(step) == Approx(2 + 4 - 1));
}
