#include "fabrication/tri_mesh.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "fabrication/mesh_primitives.h"

using namespace squama::fab;

TEST_CASE("tri mesh: a 2 x 3 x 4 box has volume 24, area 52 and a 6 square-unit footprint") {
  const TriMesh box = box_mesh({1, 2, 3}, {3, 5, 7});
  CHECK(signed_volume(box) == Approx(24.0));
  CHECK(surface_area(box) == Approx(52.0));
  CHECK(projected_top_area(box) == Approx(6.0));  // only the upward face counts
  const Box3 b = bounding_box(box);
  CHECK(b.min == Point3{1, 2, 3});
  CHECK(b.max == Point3{3, 5, 7});
  CHECK(euler_characteristic(box) == 2);
}

TEST_CASE("tri mesh: reversing every triangle flips the sign of the volume") {
  TriMesh box = box_mesh({0, 0, 0}, {1, 2, 3});
  for (auto& t : box.triangles) std::swap(t[1], t[2]);
  CHECK(signed_volume(box) == Approx(-6.0));
  CHECK(projected_top_area(box) == Approx(2.0));  // the bottom face now looks up
}

TEST_CASE(
    "tri mesh: appending a disjoint box adds its volume and keeps each index on its own vertices") {
  TriMesh a = box_mesh({0, 0, 0}, {1, 1, 1});
  const TriMesh b = box_mesh({5, 0, 0}, {7, 1, 1});
  append(a, b);
  CHECK(a.vertices.size() == 16);
  CHECK(a.triangles.size() == 24);
  CHECK(signed_volume(a) == Approx(3.0));
  CHECK(euler_characteristic(a) == 4);  // two spheres
  for (size_t t = 12; t < 24; ++t)
    for (int k : a.triangles[t]) CHECK(a.vertices[k][0] >= 5.0);
}

TEST_CASE("tri mesh: a quarter turn about +z then an offset maps the box where expected") {
  const TriMesh box = box_mesh({0, 0, 0}, {2, 1, 1});
  const TriMesh t = transformed(box, std::acos(-1.0) / 2.0, {10, 0, 5});
  const Box3 b = bounding_box(t);
  CHECK(b.min[0] == Approx(9.0));
  CHECK(b.max[0] == Approx(10.0));
  CHECK(b.min[1] == Approx(0.0).margin(1e-12));
  CHECK(b.max[1] == Approx(2.0));
  CHECK(b.min[2] == Approx(5.0));
  CHECK(signed_volume(t) == Approx(2.0));  // rigid: volume and orientation kept
}

TEST_CASE(
    "tri mesh: scaling by f scales the volume by f cubed, to_file_millimetres stores float "
    "millimetres") {
  const TriMesh box = box_mesh({0, 0, 0}, {0.1, 0.05, 0.004});
  CHECK(signed_volume(scaled(box, 3.0)) == Approx(27.0 * signed_volume(box)));
  const TriMesh mm = to_file_millimetres(box);
  const Box3 b = bounding_box(mm);
  CHECK(b.max[0] == static_cast<double>(100.0f));
  CHECK(b.max[2] == static_cast<double>(static_cast<float>(0.004 * 1000.0)));
  CHECK(signed_volume(mm) == Approx(100.0 * 50.0 * 4.0).epsilon(1e-6));
}
