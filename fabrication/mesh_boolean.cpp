// The CGAL corefinement translation unit (slow to compile; keep it alone).
#include "fabrication/mesh_boolean.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>

#include <string>

#include "engine/util/check.h"
#include "fabrication/cgal_mesh.h"

namespace squama::fab {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

Mesh to_cgal(const TriMesh& in, const char* role) {
  Mesh m;
  const bool manifold = add_trimesh(in, m);
  SQUAMA_ASSERT(manifold, std::string("boolean ") + role + " is not 2-manifold");
  return m;
}

TriMesh from_cgal(Mesh& m) {
  m.collect_garbage();
  TriMesh out;
  out.vertices.reserve(m.number_of_vertices());
  for (Mesh::Vertex_index v : m.vertices()) {
    const auto& p = m.point(v);
    out.vertices.push_back(
        {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  for (Mesh::Face_index f : m.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (Mesh::Vertex_index v : m.vertices_around_face(m.halfedge(f))) {
      SQUAMA_ASSERT(k < 3, "boolean result has a non-triangular face");
      t[k++] = static_cast<int>(v.idx());
    }
    SQUAMA_ASSERT(k == 3, "boolean result has a degenerate face");
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace

TriMesh mesh_difference(const TriMesh& a, const TriMesh& b) {
  Mesh ma = to_cgal(a, "minuend"), mb = to_cgal(b, "cutter"), out;
  SQUAMA_ASSERT(PMP::corefine_and_compute_difference(ma, mb, out),
                "CGAL corefinement could not compute a difference");
  return from_cgal(out);
}

TriMesh mesh_union(const TriMesh& a, const TriMesh& b) {
  Mesh ma = to_cgal(a, "operand"), mb = to_cgal(b, "operand"), out;
  SQUAMA_ASSERT(PMP::corefine_and_compute_union(ma, mb, out),
                "CGAL corefinement could not compute a union");
  return from_cgal(out);
}

}  // namespace squama::fab
