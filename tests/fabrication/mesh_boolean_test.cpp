#include "fabrication/mesh_boolean.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "fabrication/mesh_primitives.h"
#include "fabrication/mesh_validity.h"
#include "fabrication/tri_mesh.h"

using namespace squama::fab;

TEST_CASE("mesh boolean: a box minus a through bar is a valid solid with one hole") {
  const TriMesh plate = box_mesh({0, 0, 0}, {10, 6, 2});
  const TriMesh bar = box_mesh({4, 2, -1}, {6, 4, 3});  // pokes out above and below
  const TriMesh holed = mesh_difference(plate, bar);
  const SolidCheck c = check_solid(holed);
  INFO(c.problems());
  REQUIRE(c.ok());
  CHECK(c.volume == Approx(120.0 - 8.0));
  CHECK(euler_characteristic(holed) == 0);  // genus 1: one through hole
}

TEST_CASE("mesh boolean: batched disjoint cutters cut every hole at once") {
  const TriMesh plate = box_mesh({0, 0, 0}, {10, 6, 2});
  TriMesh cutters = box_mesh({1, 1, -1}, {2, 2, 3});
  append(cutters, box_mesh({5, 1, -1}, {6, 3, 3}));
  append(cutters, cylinder_mesh({8, 4}, 0.5, -1.0, 3.0, 16));
  const TriMesh holed = mesh_difference(plate, cutters);
  REQUIRE(check_solid(holed).ok());
  const double cyl = 0.5 * 16 * 0.25 * std::sin(2.0 * std::acos(-1.0) / 16) * 2.0;
  CHECK(signed_volume(holed) == Approx(120.0 - 2.0 - 4.0 - cyl));
  CHECK(euler_characteristic(holed) == 2 - 2 * 3);
}

TEST_CASE("mesh boolean: the union of two overlapping boxes has inclusion-exclusion volume") {
  const TriMesh u = mesh_union(box_mesh({0, 0, 0}, {2, 2, 2}), box_mesh({1, 1, 1}, {3, 3, 3}));
  const SolidCheck c = check_solid(u);
  REQUIRE(c.ok());
  CHECK(c.volume == Approx(8.0 + 8.0 - 1.0));
  const Box3 b = bounding_box(u);
  CHECK(b.min == Point3{0, 0, 0});
  CHECK(b.max == Point3{3, 3, 3});
}

TEST_CASE("mesh boolean: subtracting a disjoint cutter leaves the volume unchanged") {
  const TriMesh d = mesh_difference(box_mesh({0, 0, 0}, {1, 1, 1}), box_mesh({5, 5, 5}, {6, 6, 6}));
  CHECK(signed_volume(d) == Approx(1.0));
}
