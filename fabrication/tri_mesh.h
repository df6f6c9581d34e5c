// An indexed triangle mesh as plain data: the interface between squama's
// fabrication code and the mesh libraries (CGAL, assimp), so that only the
// files implementing mesh_boolean.h / mesh_validity.h / mesh_io.h include them.
// Units are whatever the producer states (metres inside, millimetres in files);
// triangles are counter-clockwise seen from outside.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace squama::fab {

using Point3 = std::array<double, 3>;

struct TriMesh {
  std::vector<Point3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// A mesh with the name a file gives it (an STL header, a 3MF object name).
struct NamedMesh {
  std::string name;
  TriMesh mesh;
};

struct Box3 {
  Point3 min{0, 0, 0};
  Point3 max{0, 0, 0};
};

// Signed volume (divergence theorem); positive for an outward-oriented closed mesh.
double signed_volume(const TriMesh& mesh);
// The outward unit normal of triangle `t` from its counter-clockwise winding
// (zero for a degenerate triangle).
Point3 facet_normal(const TriMesh& mesh, const std::array<int, 3>& t);
// Total surface area.
double surface_area(const TriMesh& mesh);
// Area of the mesh's upward-facing surface projected onto the xy plane: for a
// part without overhangs (our plates and scales) its footprint on the print bed.
double projected_top_area(const TriMesh& mesh);
Box3 bounding_box(const TriMesh& mesh);

// Appends `b` to `a` (vertex indices shifted). Disjoint closed solids stay a
// valid closed solid, so boolean cutters can be batched into one mesh.
void append(TriMesh& a, const TriMesh& b);

// Rotates by `angle` (rad) about +z, then translates by `offset`.
TriMesh transformed(const TriMesh& mesh, double angle, const Point3& offset);
TriMesh scaled(const TriMesh& mesh, double factor);

// Metres to millimetres, rounded to float precision: the exact coordinates a
// binary STL stores, so that checks run on what is written.
TriMesh to_file_millimetres(const TriMesh& metres);

// Euler characteristic V - E + F (edges counted once per vertex pair).
int euler_characteristic(const TriMesh& mesh);

}  // namespace squama::fab
