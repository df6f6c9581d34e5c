#include "fabrication/stl_binary.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "fabrication/mesh_primitives.h"
#include "fabrication/source_meshes.h"

using namespace squama::fab;

namespace {

std::uint32_t u32_at(const std::string& bytes, size_t offset) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + offset, 4);
  return v;
}

float f32_at(const std::string& bytes, size_t offset) {
  float v = 0;
  std::memcpy(&v, bytes.data() + offset, 4);
  return v;
}

// Triangles whose stored normal is not the unit normal of their stored
// corners' counter-clockwise winding (what admesh reports as "normals fixed").
int wrong_normals(const std::string& bytes) {
  const std::uint32_t n = u32_at(bytes, 80);
  int wrong = 0;
  for (std::uint32_t t = 0; t < n; ++t) {
    const size_t at = 84 + 50 * size_t(t);
    double v[4][3];
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c) v[k][c] = f32_at(bytes, at + 12 * k + 4 * c);
    double e1[3], e2[3];
    for (int c = 0; c < 3; ++c) e1[c] = v[2][c] - v[1][c], e2[c] = v[3][c] - v[1][c];
    const double w[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double dot = (w[0] * v[0][0] + w[1] * v[0][1] + w[2] * v[0][2]) / len;
    const double norm = std::sqrt(v[0][0] * v[0][0] + v[0][1] * v[0][1] + v[0][2] * v[0][2]);
    wrong += !(dot > 1.0 - 1e-6 && std::abs(norm - 1.0) < 1e-6);
  }
  return wrong;
}

}  // namespace

TEST_CASE(
    "stl binary: an 80-byte header that is not ASCII STL's, a count and 50 bytes per triangle") {
  const NamedMesh box{"box", box_mesh({0, 0, 0}, {10, 20, 30})};
  const std::string bytes = stl_binary_bytes(box);
  REQUIRE(bytes.size() == 84 + 50 * 12);
  CHECK(u32_at(bytes, 80) == 12);
  CHECK(bytes.rfind("solid", 0) == std::string::npos);
  CHECK(bytes.substr(0, 80).find("box") != std::string::npos);
  for (size_t t = 0; t < 12; ++t) CHECK(bytes[84 + 50 * t + 48] == '\0');
}

TEST_CASE("stl binary: every facet normal is the unit normal of its winding") {
  // A box (axis-aligned), a cylinder (slanted facets) and the shipped scale
  // meshes (ramps): assimp's writer got 60-86% of these wrong.
  CHECK(wrong_normals(stl_binary_bytes({"box", box_mesh({-1, 2, 0}, {4, 5, 6})})) == 0);
  CHECK(wrong_normals(stl_binary_bytes({"c", cylinder_mesh({0, 5}, 1.0, 0.0, 2.0, 24)})) == 0);
  for (const SourceMesh& s : source_meshes()) {
    INFO(s.file);
    CHECK(wrong_normals(stl_binary_bytes({s.file, to_file_millimetres(s.mesh)})) == 0);
  }
  // A flipped triangle is caught by the check itself.
  std::string bytes = stl_binary_bytes({"box", box_mesh({0, 0, 0}, {1, 1, 1})});
  for (int c = 0; c < 3; ++c) {
    float f = -f32_at(bytes, 84 + 4 * c);
    std::memcpy(bytes.data() + 84 + 4 * c, &f, 4);
  }
  CHECK(wrong_normals(bytes) == 1);
}
