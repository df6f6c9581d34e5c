// Binary STL out (squama's own writer: assimp's STL exporter writes facet
// normals that disagree with the winding on most facets). Meshes are passed
// in file units (millimetres for everything squama writes).
#pragma once

#include <string>

#include "fabrication/tri_mesh.h"

namespace squama::fab {

// The bytes of a binary STL holding one mesh: an 80-byte header naming the
// part (never starting with "solid", which readers take for ASCII STL), the
// triangle count, and per triangle its unit normal from the counter-clockwise
// winding of the float coordinates written, the three corners and a zero
// attribute word. Little-endian.
std::string stl_binary_bytes(const NamedMesh& part);

}  // namespace squama::fab
