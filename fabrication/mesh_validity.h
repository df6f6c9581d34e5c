// Is a triangle mesh a printable solid? Closed, 2-manifold (edges and
// vertices), no degenerate or self-intersecting faces, bounds a positive volume.
// Every mesh squama writes passes require_solid() first.
#pragma once

#include <string>

#include "fabrication/tri_mesh.h"

namespace squama::fab {

struct SolidCheck {
  bool manifold = false;      // every edge has at most two faces, consistently oriented
  bool closed = false;        // no border edges
  int non_manifold_vertices = 0;
  int degenerate_faces = 0;
  bool self_intersecting = true;
  bool bounds_volume = false;  // consistently oriented outward, components nested properly
  double volume = 0.0;         // in the mesh's units cubed
  bool ok() const;
  std::string problems() const;  // empty when ok()
};

SolidCheck check_solid(const TriMesh& mesh);

// Throws InternalError naming `what` and the problems when the mesh is not a valid solid.
void require_solid(const TriMesh& mesh, const std::string& what);

}  // namespace squama::fab
