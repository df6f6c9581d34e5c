#include "fabrication/mesh_io.h"

#include <catch2/catch.hpp>

#include <fstream>

#include "engine/util/atomic_file.h"
#include "fabrication/mesh_primitives.h"
#include "fabrication/stl_binary.h"
#include "fabrication/three_mf.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

TEST_CASE("mesh io: an STL reads back welded, with the same triangles and volume") {
  const NamedMesh box{"box", box_mesh({-5, 0, 1}, {10, 20, 30})};
  const auto dir = test::temp_dir("mesh_io_stl");
  write_file_atomic(dir / "box.stl", stl_binary_bytes(box));
  const std::vector<NamedMesh> back = read_mesh_file(dir / "box.stl");
  REQUIRE(back.size() == 1);
  CHECK(back[0].mesh.vertices.size() == 8);  // STL repeats corners; read_mesh_file welds them
  CHECK(back[0].mesh.triangles.size() == 12);
  CHECK(signed_volume(back[0].mesh) == Approx(signed_volume(box.mesh)));
  CHECK(euler_characteristic(back[0].mesh) == 2);
}

// assimp names a 3MF's objects "Object_<id>" whatever their name attribute
// says; three_mf_test reads the names from the model itself.
TEST_CASE("mesh io: a 3MF reads back part by part, placed by its build items") {
  const std::vector<ThreeMfPart> parts = {{"a", box_mesh({0, 0, 0}, {1, 1, 1})},
                                          {"b", box_mesh({5, 0, 0}, {7, 1, 1})},
                                          {"c", cylinder_mesh({0, 5}, 1.0, 0.0, 2.0, 12)}};
  const auto dir = test::temp_dir("mesh_io_3mf");
  write_file_atomic(dir / "parts.3mf", three_mf_bytes(parts));
  const std::vector<NamedMesh> back = read_mesh_file(dir / "parts.3mf");
  REQUIRE(back.size() == 3);
  for (size_t i = 0; i < parts.size(); ++i) {
    INFO(parts[i].name);
    CHECK(signed_volume(back[i].mesh) == Approx(signed_volume(parts[i].mesh)).epsilon(1e-5));
    // Stored about its own origin, placed back by the item's translation.
    const Box3 b = bounding_box(back[i].mesh), want = bounding_box(parts[i].mesh);
    for (int c = 0; c < 3; ++c) {
      CHECK(b.min[c] == Approx(want.min[c]).margin(1e-6));
      CHECK(b.max[c] == Approx(want.max[c]).margin(1e-6));
    }
  }
}

TEST_CASE("mesh io: a missing or unreadable mesh file is a user error naming it") {
  const auto dir = test::temp_dir("mesh_io_bad");
  CHECK_THAT(test::error_of([&] { read_mesh_file(dir / "nope.stl"); }),
             Catch::Contains("nope.stl: no such mesh file"));
  std::ofstream(dir / "junk.stl") << "this is not a mesh";
  CHECK_THAT(test::error_of([&] { read_mesh_file(dir / "junk.stl"); }),
             Catch::Contains("junk.stl: cannot read mesh"));
}
