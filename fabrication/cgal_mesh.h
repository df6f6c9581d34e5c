// A TriMesh into a CGAL Surface_mesh (of any kernel's points), for the CGAL
// translation units only (mesh_boolean, mesh_validity, mesh_interference):
// this header names no CGAL type itself, so it costs nothing to the others.
#pragma once

#include <vector>

#include "fabrication/tri_mesh.h"

namespace squama::fab {

// Appends `in` to `m`. Returns false at the first face that would break
// 2-manifoldness (m then holds the faces before it).
template <class Mesh>
bool add_trimesh(const TriMesh& in, Mesh& m) {
  std::vector<typename Mesh::Vertex_index> v;
  v.reserve(in.vertices.size());
  for (const auto& p : in.vertices) v.push_back(m.add_vertex(typename Mesh::Point(p[0], p[1], p[2])));
  for (const auto& t : in.triangles)
    if (m.add_face(v[t[0]], v[t[1]], v[t[2]]) == Mesh::null_face()) return false;
  return true;
}

}  // namespace squama::fab
