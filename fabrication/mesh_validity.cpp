// The CGAL validation translation unit (inexact constructions suffice: only predicates).
#include "fabrication/mesh_validity.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <vector>

#include "engine/util/check.h"
#include "fabrication/cgal_mesh.h"

namespace squama::fab {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

}  // namespace

bool SolidCheck::ok() const {
  return manifold && closed && non_manifold_vertices == 0 && degenerate_faces == 0 &&
         !self_intersecting && bounds_volume && volume > 0.0;
}

std::string SolidCheck::problems() const {
  std::string p;
  auto add = [&p](const std::string& s) { p += (p.empty() ? "" : ", ") + s; };
  if (!manifold) add("non-manifold or inconsistently oriented edges");
  if (manifold && !closed) add("not closed (border edges)");
  if (non_manifold_vertices > 0) add(std::to_string(non_manifold_vertices) + " non-manifold vertices");
  if (degenerate_faces > 0) add(std::to_string(degenerate_faces) + " degenerate faces");
  if (manifold && self_intersecting) add("self-intersecting");
  if (manifold && closed && !self_intersecting && !bounds_volume) add("does not bound a volume");
  if (bounds_volume && volume <= 0.0) add("volume " + std::to_string(volume) + " <= 0");
  return p;
}

SolidCheck check_solid(const TriMesh& in) {
  SolidCheck c;
  Mesh m;
  c.manifold = add_trimesh(in, m);
  if (!c.manifold || in.triangles.empty()) {
    c.manifold = false;
    return c;
  }
  c.closed = CGAL::is_closed(m);
  std::vector<Mesh::Halfedge_index> nm;
  PMP::non_manifold_vertices(m, std::back_inserter(nm));
  c.non_manifold_vertices = static_cast<int>(nm.size());
  for (Mesh::Face_index f : m.faces())
    if (PMP::is_degenerate_triangle_face(f, m)) ++c.degenerate_faces;
  c.self_intersecting = PMP::does_self_intersect(m);
  if (c.closed && !c.self_intersecting && c.non_manifold_vertices == 0) {
    c.bounds_volume = PMP::does_bound_a_volume(m);
    c.volume = PMP::volume(m);
  }
  return c;
}

void require_solid(const TriMesh& mesh, const std::string& what) {
  SolidCheck c = check_solid(mesh);
  SQUAMA_ASSERT(c.ok(), what + " is not a valid solid: " + c.problems());
}

}  // namespace squama::fab
