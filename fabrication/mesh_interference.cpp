// A CGAL translation unit (slow to compile; keep it small).
#include "fabrication/mesh_interference.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Surface_mesh.h>

#include "engine/util/check.h"
#include "fabrication/cgal_mesh.h"

namespace squama::fab {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

Mesh to_cgal(const TriMesh& in) {
  Mesh m;
  const bool manifold = add_trimesh(in, m);
  SQUAMA_ASSERT(manifold, "interference operand is not 2-manifold");
  return m;
}

}  // namespace

bool solids_interfere(const TriMesh& a, const TriMesh& b) {
  const Box3 ba = bounding_box(a), bb = bounding_box(b);
  for (int c = 0; c < 3; ++c)
    if (ba.max[c] < bb.min[c] || bb.max[c] < ba.min[c]) return false;
  const Mesh ma = to_cgal(a), mb = to_cgal(b);
  return CGAL::Polygon_mesh_processing::do_intersect(
      ma, mb, CGAL::parameters::do_overlap_test_of_bounded_sides(true),
      CGAL::parameters::do_overlap_test_of_bounded_sides(true));
}

}  // namespace squama::fab
