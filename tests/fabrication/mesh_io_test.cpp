#include "fabrication/mesh_io.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "engine/util/atomic_file.h"
#include "fabrication/mesh_primitives.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

namespace {

std::uint32_t u32_at(const std::string& bytes, size_t offset) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + offset, 4);
  return v;
}

}  // namespace

TEST_CASE("mesh io: a binary STL is an 80-byte header, a count and 50 bytes per triangle") {
  const NamedMesh box{"box", box_mesh({0, 0, 0}, {10, 20, 30})};
  const std::string bytes = stl_binary_bytes(box);
  REQUIRE(bytes.size() == 84 + 50 * 12);
  CHECK(u32_at(bytes, 80) == 12);
}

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

TEST_CASE("mesh io: a 3MF holds every part as its own mesh") {
  const std::vector<NamedMesh> parts = {{"a", box_mesh({0, 0, 0}, {1, 1, 1})},
                                        {"b", box_mesh({5, 0, 0}, {7, 1, 1})},
                                        {"c", cylinder_mesh({0, 5}, 1.0, 0.0, 2.0, 12)}};
  const auto dir = test::temp_dir("mesh_io_3mf");
  write_file_atomic(dir / "parts.3mf", three_mf_bytes(parts));
  const std::vector<NamedMesh> back = read_mesh_file(dir / "parts.3mf");
  REQUIRE(back.size() == 3);
  double total = 0;
  for (const NamedMesh& m : back) total += signed_volume(m.mesh);
  CHECK(total == Approx(1.0 + 2.0 + signed_volume(parts[2].mesh)).epsilon(1e-5));
}

TEST_CASE("mesh io: a missing or unreadable mesh file is a user error naming it") {
  const auto dir = test::temp_dir("mesh_io_bad");
  CHECK_THAT(test::error_of([&] { read_mesh_file(dir / "nope.stl"); }),
             Catch::Contains("nope.stl: no such mesh file"));
  std::ofstream(dir / "junk.stl") << "this is not a mesh";
  CHECK_THAT(test::error_of([&] { read_mesh_file(dir / "junk.stl"); }),
             Catch::Contains("junk.stl: cannot read mesh"));
}
