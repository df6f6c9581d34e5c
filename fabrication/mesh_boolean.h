// Boolean operations on closed triangle meshes (CGAL Polygon Mesh Processing
// corefinement with exact constructions, results rounded to double).
// Inputs must be closed, 2-manifold, free of self-intersections and bound a
// volume; a cutter may be several disjoint solids batched in one TriMesh.
// A failed operation is a bug in the caller's geometry: InternalError.
#pragma once

#include "fabrication/tri_mesh.h"

namespace squama::fab {

TriMesh mesh_difference(const TriMesh& a, const TriMesh& b);  // a minus b
TriMesh mesh_union(const TriMesh& a, const TriMesh& b);

}  // namespace squama::fab
