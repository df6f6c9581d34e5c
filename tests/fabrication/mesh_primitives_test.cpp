#include "fabrication/mesh_primitives.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "engine/util/check.h"
#include "fabrication/mesh_validity.h"

using namespace squama;
using namespace squama::fab;

namespace {

const double kPi = std::acos(-1.0);

void require_valid(const TriMesh& m) {
  const SolidCheck c = check_solid(m);
  INFO(c.problems());
  REQUIRE(c.ok());
}

}  // namespace

TEST_CASE("mesh primitives: a box is a valid outward solid") {
  const TriMesh b = box_mesh({0, 0, 0}, {3, 2, 1});
  require_valid(b);
  CHECK(check_solid(b).volume == Approx(6.0));
}

TEST_CASE("mesh primitives: an L-shaped prism is valid with volume area x height") {
  // Non-convex outline: area 3 (2 x 2 square minus a 1 x 1 corner).
  const std::vector<Vec2> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const TriMesh m = prism_mesh(l, 0.5, 2.5);
  require_valid(m);
  CHECK(signed_volume(m) == Approx(6.0));
  CHECK(projected_top_area(m) == Approx(3.0));
}

TEST_CASE("mesh primitives: a 24-gon cylinder has the polygon's volume, just under pi r^2 h") {
  const int n = 24;
  const TriMesh c = cylinder_mesh({1, -1}, 2.0, 0.0, 3.0, n);
  require_valid(c);
  const double polygon_area = 0.5 * n * 4.0 * std::sin(2.0 * kPi / n);
  CHECK(signed_volume(c) == Approx(polygon_area * 3.0));
  CHECK(signed_volume(c) < kPi * 4.0 * 3.0);
  const Box3 b = bounding_box(c);
  CHECK(b.max[0] == Approx(3.0));  // vertex 0 at angle 0
}

TEST_CASE("mesh primitives: circle points run counter-clockwise on the circle from angle 0") {
  const std::vector<Vec2> p = circle_points({0.5, 0.25}, 1.5, 8);
  REQUIRE(p.size() == 8);
  CHECK(p[0].x == Approx(2.0));
  CHECK(p[0].y == Approx(0.25));
  for (size_t k = 0; k < p.size(); ++k) {
    CHECK(std::hypot(p[k].x - 0.5, p[k].y - 0.25) == Approx(1.5));
    const Vec2 a = p[k], b = p[(k + 1) % p.size()];
    CHECK((a.x - 0.5) * (b.y - 0.25) - (a.y - 0.25) * (b.x - 0.5) > 0.0);
  }
}

TEST_CASE("mesh primitives: a profile extruded along y has volume profile area x length") {
  // A right triangle in (x, z) of area 2, extruded 3 along y: a sawtooth tooth.
  const std::vector<Vec2> tooth = {{0, 0}, {2, 0}, {0, 2}};
  const TriMesh m = profile_extrusion_mesh(tooth, -1.0, 2.0);
  require_valid(m);
  CHECK(signed_volume(m) == Approx(6.0));
  const Box3 b = bounding_box(m);
  CHECK(b.min[1] == Approx(-1.0));
  CHECK(b.max[2] == Approx(2.0));
}

TEST_CASE("mesh primitives: a square loft is a frustum with the analytic volume, steps included") {
  auto square = [](double h, double z) {
    return LoftRing{{{-h, -h}, {h, -h}, {h, h}, {-h, h}}, z};
  };
  // Bottom 2 x 2, top 1 x 1, height 3: V = h/3 (A1 + A2 + sqrt(A1 A2)) = 7.
  const TriMesh frustum = loft_mesh({square(1.0, 0.0), square(0.5, 3.0)});
  require_valid(frustum);
  CHECK(signed_volume(frustum) == Approx(7.0));
  // A flat step (equal heights) between two prisms: 4 x 1 + 1 x 2 = 6.
  const TriMesh stepped =
      loft_mesh({square(1.0, 0.0), square(1.0, 1.0), square(0.5, 1.0), square(0.5, 3.0)});
  require_valid(stepped);
  CHECK(signed_volume(stepped) == Approx(6.0));
}

TEST_CASE("mesh primitives: a prism of zero height or a loft of one ring is an internal error") {
  CHECK_THROWS_AS(prism_mesh({{0, 0}, {1, 0}, {0, 1}}, 1.0, 1.0), InternalError);
  CHECK_THROWS_AS(loft_mesh({LoftRing{{{0, 0}, {1, 0}, {0, 1}}, 0.0}}), InternalError);
}
