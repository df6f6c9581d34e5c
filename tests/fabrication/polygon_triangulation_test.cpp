#include "fabrication/polygon_triangulation.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/util/check.h"

using namespace squama;
using namespace squama::fab;

namespace {

double twice_area(const std::vector<Vec2>& p, const std::array<int, 3>& t) {
  const Vec2 a = p[t[0]], b = p[t[1]], c = p[t[2]];
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// n-2 counter-clockwise triangles that tile the polygon exactly and use every vertex.
void check_tiling(const std::vector<Vec2>& outline) {
  const auto tris = triangulate_polygon(outline);
  REQUIRE(tris.size() == outline.size() - 2);
  double sum = 0;
  std::set<int> used;
  for (const auto& t : tris) {
    CHECK(twice_area(outline, t) > 0.0);
    sum += twice_area(outline, t);
    used.insert(t.begin(), t.end());
  }
  CHECK(sum == Approx(twice_signed_area(outline)));
  CHECK(used.size() == outline.size());
}

}  // namespace

TEST_CASE(
    "polygon triangulation: signed area is positive counter-clockwise and negative clockwise") {
  std::vector<Vec2> sq = {{0, 0}, {2, 0}, {2, 3}, {0, 3}};
  CHECK(twice_signed_area(sq) == Approx(12.0));
  std::reverse(sq.begin(), sq.end());
  CHECK(twice_signed_area(sq) == Approx(-12.0));
}

TEST_CASE("polygon triangulation: convex, L-shaped and comb outlines tile into n-2 ccw triangles") {
  check_tiling({{0, 0}, {1, 0}, {1.5, 0.8}, {0.5, 1.5}, {-0.5, 0.8}});
  check_tiling({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  // A comb: three teeth with deep reflex notches between them.
  check_tiling({{0, 0},
                {5, 0},
                {5, 3},
                {4, 3},
                {4, 1},
                {3, 1},
                {3, 3},
                {2, 3},
                {2, 1},
                {1, 1},
                {1, 3},
                {0, 3}});
}

TEST_CASE(
    "polygon triangulation: the keyed slot outline (a square with one chamfered side) tiles") {
  // The shape of chassis slots: chamfers at the +x corners.
  check_tiling({{-1, -1}, {0.7, -1}, {1, -0.7}, {1, 0.7}, {0.7, 1}, {-1, 1}});
}

TEST_CASE("polygon triangulation: a clockwise outline or one of two points is an internal error") {
  CHECK_THROWS_AS(triangulate_polygon({{0, 0}, {0, 1}, {1, 0}}), InternalError);
  CHECK_THROWS_AS(triangulate_polygon({{0, 0}, {1, 0}}), InternalError);
}
