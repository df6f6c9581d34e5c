#include "fabrication/joint_sweep.h"

#include <cmath>

#include "fabrication/chassis_mesh.h"
#include "fabrication/link_stack.h"
#include "fabrication/mesh_interference.h"

namespace squama::fab {

namespace {

// Everything that moves with `link`, in its frame (metres).
std::vector<NamedMesh> link_side(const Project& p, const FabricationResult& fab, int link) {
  std::vector<NamedMesh> side = fab.link_parts[link];
  const ChassisLayout& lay = fab.layouts[link];
  TriMesh scales;
  for (const Slot& s : lay.slots)
    append(scales, mounted_scale(fab.link_scale[link], s, fab.scale_flange + lay.thickness));
  if (!scales.triangles.empty()) side.push_back({"scales", scales});
  const LinkPlan& plan = fab.plan.links[link];
  for (const ServoSeat& seat : plan.seats)
    side.push_back({"servo_" + p.joints[seat.joint].name, seated_servo_case(seat, plan.z)});
  for (size_t j = 0; j < p.joints.size(); ++j)
    if (p.joints[j].child == link)
      for (const NamedMesh& m : fab.joint_parts[j])
        side.push_back({p.joints[j].name + "_" + m.name, m.mesh});
  return side;
}

}  // namespace

std::vector<double> sweep_angles(const Joint& joint, double step) {
  const int n = std::max(1, static_cast<int>(std::ceil((joint.upper - joint.lower) / step)));
  std::vector<double> a;
  for (int k = 0; k <= n; ++k) a.push_back(joint.lower + (joint.upper - joint.lower) * k / n);
  return a;
}

namespace {

// `side` (in the child's frame) in its parent's frame at joint angle q:
// T(parent_anchor) R(q) T(-child_anchor).
std::vector<TriMesh> placed(const std::vector<NamedMesh>& side, const Joint& joint, double q) {
  const Vec2 off = joint.parent_anchor - rotate(joint.child_anchor, q);
  std::vector<TriMesh> out;
  for (const NamedMesh& m : side) out.push_back(transformed(m.mesh, q, {off.x, off.y, 0.0}));
  return out;
}

}  // namespace

std::vector<Interference> sweep_siblings(const Project& p, const FabricationResult& fab, double step) {
  std::vector<Interference> found;
  for (size_t a = 0; a < p.joints.size(); ++a)
    for (size_t b = a + 1; b < p.joints.size(); ++b) {
      const Joint &ja = p.joints[a], &jb = p.joints[b];
      if (ja.parent != jb.parent) continue;
      const std::vector<NamedMesh> side_a = link_side(p, fab, ja.child), side_b = link_side(p, fab, jb.child);
      const std::vector<double> qb = sweep_angles(jb, step);
      for (double qa : sweep_angles(ja, step)) {
        const std::vector<TriMesh> at_a = placed(side_a, ja, qa);
        for (double q : qb) {
          const std::vector<TriMesh> at_b = placed(side_b, jb, q);
          for (size_t i = 0; i < at_a.size(); ++i)
            for (size_t k = 0; k < at_b.size(); ++k)
              if (solids_interfere(at_a[i], at_b[k]))
                found.push_back({static_cast<int>(a), qa, p.links[ja.child].name + ":" + side_a[i].name,
                                 p.links[jb.child].name + ":" + side_b[k].name, static_cast<int>(b), q});
        }
      }
    }
  return found;
}

std::vector<Interference> sweep_joints(const Project& p, const FabricationResult& fab,
                                       double step) {
  std::vector<Interference> found;
  for (size_t j = 0; j < p.joints.size(); ++j) {
    const Joint& joint = p.joints[j];
    const std::vector<NamedMesh> parent = link_side(p, fab, joint.parent);
    const std::vector<NamedMesh> child = link_side(p, fab, joint.child);
    for (double q : sweep_angles(joint, step)) {
      // The child in the parent's frame: T(parent_anchor) R(q) T(-child_anchor).
      const Vec2 off = joint.parent_anchor - rotate(joint.child_anchor, q);
      for (const NamedMesh& c : child) {
        const TriMesh moved = transformed(c.mesh, q, {off.x, off.y, 0.0});
        for (const NamedMesh& m : parent)
          if (solids_interfere(m.mesh, moved))
            found.push_back({static_cast<int>(j), q, p.links[joint.parent].name + ":" + m.name,
                             p.links[joint.child].name + ":" + c.name});
      }
    }
  }
  return found;
}

}  // namespace squama::fab
