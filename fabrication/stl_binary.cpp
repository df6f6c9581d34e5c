#include "fabrication/stl_binary.h"

#include <cstdint>
#include <cstring>

#include "engine/util/check.h"

namespace squama::fab {

namespace {

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void put_f32(std::string& out, float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  put_u32(out, bits);
}

}  // namespace

std::string stl_binary_bytes(const NamedMesh& part) {
  const TriMesh& m = part.mesh;
  SQUAMA_ASSERT(m.triangles.size() <= 0xffffffffu, "too many triangles for STL");
  std::string out;
  out.reserve(84 + 50 * m.triangles.size());
  std::string header = "squama binary STL, mm: " + part.name;
  header.resize(80, ' ');
  out += header;
  put_u32(out, static_cast<std::uint32_t>(m.triangles.size()));
  // The normal comes from the coordinates as stored (float), so a reader
  // recomputing it from the file's winding gets the same vector.
  TriMesh corners;
  corners.vertices.resize(3);
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) corners.vertices[k][c] = static_cast<float>(m.vertices[t[k]][c]);
    const Point3 n = facet_normal(corners, {0, 1, 2});
    for (int c = 0; c < 3; ++c) put_f32(out, static_cast<float>(n[c]));
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) put_f32(out, static_cast<float>(corners.vertices[k][c]));
    out.push_back('\0');
    out.push_back('\0');
  }
  return out;
}

}  // namespace squama::fab
