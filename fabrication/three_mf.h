// 3MF out (squama's own writer; 3MF Core Specification 1.2.3): one package
// with a named object per part and a build item per object, which
// PrusaSlicer, Cura and assimp read. Meshes are passed in millimetres.
#pragma once

#include <string>
#include <vector>

#include "fabrication/tri_mesh.h"

namespace squama::fab {

struct ThreeMfPart {
  std::string name;       // the object's name, shown by slicers
  TriMesh mesh;           // mm, in build-plate coordinates
  bool printable = true;  // false: shown but not printed (servos, screws): printable="0"
};

// The bytes of a 3MF package: [Content_Types].xml, _rels/.rels and
// 3D/3dmodel.model (unit millimetre). Each object's vertices are stored
// relative to its bounding box's bottom centre and its build item carries
// the translation back, so a slicer sees each part with its own origin at
// the place it was given. Deterministic: the same parts give the same bytes.
std::string three_mf_bytes(const std::vector<ThreeMfPart>& parts);

}  // namespace squama::fab
