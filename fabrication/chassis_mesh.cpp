#include "fabrication/chassis_mesh.h"

#include "fabrication/mesh_boolean.h"
#include "fabrication/mesh_primitives.h"

namespace squama::fab {

namespace {

// Cutters overshoot both faces so no cutter face is coplanar with the plate's.
constexpr double kOvershoot = 1e-3;

}  // namespace

TriMesh chassis_plate_mesh(const ChassisLayout& lay, const ChassisParams& params) {
  const TriMesh plate =
      box_mesh({-lay.length / 2, -lay.width / 2, 0.0}, {lay.length / 2, lay.width / 2, lay.thickness});
  const double z0 = -kOvershoot, z1 = lay.thickness + kOvershoot;
  TriMesh cutters;
  for (const Slot& s : lay.slots)
    append(cutters, prism_mesh(slot_outline(lay, s), z0, z1));
  for (const Mount& m : lay.mounts)
    for (Vec2 h : m.holes)
      append(cutters, cylinder_mesh(h, params.mount_hole_diameter / 2, z0, z1, params.hole_segments));
  return mesh_difference(plate, cutters);
}

TriMesh mounted_scale(const TriMesh& scale, const Slot& slot, double plug_top) {
  TriMesh m = scale;
  for (auto& p : m.vertices) p = {p[0], -p[1], plug_top - p[2]};  // 180 deg about x
  return transformed(m, slot.angle, {slot.centre.x, slot.centre.y, 0.0});
}

}  // namespace squama::fab
