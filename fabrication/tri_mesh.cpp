#include "fabrication/tri_mesh.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace squama::fab {

namespace {

Point3 sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point3 cross3(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// Twice the area vector of a triangle.
Point3 area_vector(const TriMesh& m, const std::array<int, 3>& t) {
  const Point3& a = m.vertices[t[0]];
  return cross3(sub(m.vertices[t[1]], a), sub(m.vertices[t[2]], a));
}

}  // namespace

double signed_volume(const TriMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles) {
    const Point3& a = mesh.vertices[t[0]];
    const Point3& b = mesh.vertices[t[1]];
    const Point3& c = mesh.vertices[t[2]];
    Point3 bc = cross3(b, c);
    v += a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
  }
  return v / 6.0;
}

Point3 facet_normal(const TriMesh& mesh, const std::array<int, 3>& t) {
  const Point3 n = area_vector(mesh, t);
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0.0)) return {0.0, 0.0, 0.0};
  return {n[0] / len, n[1] / len, n[2] / len};
}

double surface_area(const TriMesh& mesh) {
  double s = 0;
  for (const auto& t : mesh.triangles) {
    Point3 n = area_vector(mesh, t);
    s += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  return s / 2.0;
}

double projected_top_area(const TriMesh& mesh) {
  double s = 0;
  for (const auto& t : mesh.triangles) s += std::max(0.0, area_vector(mesh, t)[2]);
  return s / 2.0;
}

Box3 bounding_box(const TriMesh& mesh) {
  Box3 b;
  if (mesh.vertices.empty()) return b;
  b.min = b.max = mesh.vertices.front();
  for (const auto& p : mesh.vertices) {
    for (int k = 0; k < 3; ++k) {
      b.min[k] = std::min(b.min[k], p[k]);
      b.max[k] = std::max(b.max[k], p[k]);
    }
  }
  return b;
}

void append(TriMesh& a, const TriMesh& b) {
  const int base = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

TriMesh transformed(const TriMesh& mesh, double angle, const Point3& offset) {
  const double c = std::cos(angle), s = std::sin(angle);
  TriMesh out = mesh;
  for (auto& p : out.vertices) {
    const double x = p[0], y = p[1];
    p = {c * x - s * y + offset[0], s * x + c * y + offset[1], p[2] + offset[2]};
  }
  return out;
}

TriMesh scaled(const TriMesh& mesh, double factor) {
  TriMesh out = mesh;
  for (auto& p : out.vertices)
    for (double& x : p) x *= factor;
  return out;
}

TriMesh to_file_millimetres(const TriMesh& metres) {
  TriMesh out = metres;
  for (auto& p : out.vertices)
    for (double& x : p) x = static_cast<double>(static_cast<float>(x * 1000.0));
  return out;
}

int euler_characteristic(const TriMesh& mesh) {
  std::set<std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  return static_cast<int>(mesh.vertices.size()) - static_cast<int>(edges.size()) +
         static_cast<int>(mesh.triangles.size());
}

}  // namespace squama::fab
