// The chassis plate of one link as a solid: a plate of the link's length and
// width (z from 0 to the plate thickness, link frame, metres) minus every
// keyed scale slot and servo mount hole of its layout, cut in one CGAL difference.
#pragma once

#include "fabrication/chassis_layout.h"
#include "fabrication/tri_mesh.h"

namespace squama::fab {

TriMesh chassis_plate_mesh(const ChassisLayout& layout, const ChassisParams& params);

// A scale part (plug z in [0, t], body above) as mounted under the plate:
// flipped about the x axis so the plug fills the slot and the body hangs
// below z = 0, its principal axis along the slot's, at the slot's centre.
TriMesh mounted_scale(const TriMesh& scale, const Slot& slot, double plate_thickness);

}  // namespace squama::fab
