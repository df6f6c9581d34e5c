#include "fabrication/mesh_validity.h"

#include <catch2/catch.hpp>

#include "engine/util/check.h"
#include "fabrication/mesh_primitives.h"

using namespace squama;
using namespace squama::fab;

TEST_CASE("mesh validity: a closed outward box is a solid with its volume") {
  const SolidCheck c = check_solid(box_mesh({0, 0, 0}, {1, 2, 3}));
  CHECK(c.ok());
  CHECK(c.problems() == "");
  CHECK(c.volume == Approx(6.0));
}

TEST_CASE("mesh validity: a box with one triangle missing is not closed") {
  TriMesh m = box_mesh({0, 0, 0}, {1, 1, 1});
  m.triangles.pop_back();
  const SolidCheck c = check_solid(m);
  CHECK_FALSE(c.ok());
  CHECK_FALSE(c.closed);
  CHECK(c.problems() == "not closed (border edges)");
}

TEST_CASE("mesh validity: an inside-out box is rejected for its negative volume") {
  TriMesh m = box_mesh({0, 0, 0}, {1, 1, 1});
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const SolidCheck c = check_solid(m);
  CHECK(c.closed);
  CHECK(c.volume == Approx(-1.0));
  CHECK_FALSE(c.ok());
  CHECK(c.problems() == "volume -1.000000 <= 0");
}

TEST_CASE("mesh validity: one flipped face makes the edges inconsistently oriented") {
  TriMesh m = box_mesh({0, 0, 0}, {1, 1, 1});
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  const SolidCheck c = check_solid(m);
  CHECK_FALSE(c.manifold);
  CHECK(c.problems() == "non-manifold or inconsistently oriented edges");
}

TEST_CASE("mesh validity: two overlapping boxes batched in one mesh self-intersect") {
  TriMesh m = box_mesh({0, 0, 0}, {2, 2, 2});
  append(m, box_mesh({1, 1, 1}, {3, 3, 3}));
  const SolidCheck c = check_solid(m);
  CHECK(c.self_intersecting);
  CHECK(c.problems() == "self-intersecting");
  // Disjoint boxes batched together are fine (boolean cutters rely on it).
  TriMesh apart = box_mesh({0, 0, 0}, {1, 1, 1});
  append(apart, box_mesh({2, 0, 0}, {3, 1, 1}));
  CHECK(check_solid(apart).ok());
  CHECK(check_solid(apart).volume == Approx(2.0));
}

TEST_CASE("mesh validity: two boxes sharing one corner vertex have a non-manifold vertex") {
  TriMesh m = box_mesh({0, 0, 0}, {1, 1, 1});
  TriMesh b = box_mesh({1, 1, 1}, {2, 2, 2});
  const int shared_in_b = [&] {
    for (size_t i = 0; i < b.vertices.size(); ++i)
      if (b.vertices[i] == Point3{1, 1, 1}) return static_cast<int>(i);
    return -1;
  }();
  const int shared_in_a = [&] {
    for (size_t i = 0; i < m.vertices.size(); ++i)
      if (m.vertices[i] == Point3{1, 1, 1}) return static_cast<int>(i);
    return -1;
  }();
  REQUIRE(shared_in_a >= 0);
  REQUIRE(shared_in_b >= 0);
  const int base = static_cast<int>(m.vertices.size());
  append(m, b);
  for (auto& t : m.triangles)
    for (int& k : t)
      if (k == base + shared_in_b) k = shared_in_a;
  const SolidCheck c = check_solid(m);
  INFO(c.problems());
  CHECK_FALSE(c.ok());
  CHECK((c.non_manifold_vertices > 0 || !c.manifold));
}

TEST_CASE("mesh validity: a zero-area triangle is counted as degenerate") {
  TriMesh m = box_mesh({0, 0, 0}, {1, 1, 1});
  // Split the first face (a, b, c) at the midpoint m of edge ab, and close the
  // crack against the neighbour (b, a, d) with the zero-area triangle (a, b, m).
  const auto t = m.triangles[0];
  const Point3 a = m.vertices[t[0]], b = m.vertices[t[1]];
  m.vertices.push_back({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2});
  const int mid = static_cast<int>(m.vertices.size()) - 1;
  m.triangles[0] = {t[0], mid, t[2]};
  m.triangles.push_back({mid, t[1], t[2]});
  m.triangles.push_back({t[0], t[1], mid});
  const SolidCheck c = check_solid(m);
  CHECK(c.manifold);
  CHECK(c.degenerate_faces == 1);
  CHECK_FALSE(c.ok());
}

TEST_CASE("mesh validity: require_solid names the part and its problems") {
  TriMesh m = box_mesh({0, 0, 0}, {1, 1, 1});
  m.triangles.pop_back();
  try {
    require_solid(m, "link head chassis");
    FAIL("require_solid accepted an open mesh");
  } catch (const InternalError& e) {
    CHECK_THAT(e.what(), Catch::Contains("link head chassis is not a valid solid: not closed"));
  }
  CHECK_NOTHROW(require_solid(box_mesh({0, 0, 0}, {1, 1, 1}), "box"));
}
