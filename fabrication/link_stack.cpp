#include "fabrication/link_stack.h"

#include <algorithm>
#include <cmath>

#include "fabrication/convex_polygon.h"
#include "fabrication/keyed_outline.h"
#include "fabrication/lx16a.h"
#include "fabrication/mesh_boolean.h"
#include "fabrication/mesh_primitives.h"

namespace squama::fab {

namespace {

// Cutters overshoot the faces they cut through, so no cutter face is coplanar with a part's.
constexpr double kOvershoot = 1e-3;
constexpr int kKeepoutSegments = 64;
constexpr int kHornSegments = 48;
// A ring's corners and cap edges sit at 10 deg steps, never on its screw hole's
// corners (hole_cutter, 24 segments: 7.5 deg + 15 deg k); 48 put them on the
// cap's edges and rounding left degenerate slivers.
constexpr int kRingSegments = 36;

TriMesh screw_holes(const LinkPlan& plan, double z0, double z1, double diameter,
                    const ChassisParams& c) {
  TriMesh holes;
  for (Vec2 s : plan.screws) append(holes, hole_cutter(s, diameter / 2, z0, z1, c.hole_segments));
  return holes;
}

// Pockets (or horn holes) in a layer from z0 to z1, where the servo's case
// (or only its horn) reaches into it.
TriMesh servo_cutters(const LinkPlan& plan, double z0, double z1) {
  TriMesh cut;
  const double eps = 1e-9, case_top = plan.z.servo_bottom + lx16a::kCaseHeight;
  for (const ServoSeat& s : plan.seats) {
    if (plan.z.servo_bottom < z1 - eps && case_top > z0 + eps) {
      const double bottom = plan.z.servo_bottom > z0 + eps ? plan.z.servo_bottom : z0 - kOvershoot;
      append(cut, prism_mesh(s.pocket, bottom, z1 + kOvershoot));
    } else if (case_top < z1 - eps && plan.z.horn_top > z0 + eps) {
      append(cut, hole_cutter(s.axis, lx16a::kHornDiameter / 2 + 0.5e-3, z0 - kOvershoot,
                              z1 + kOvershoot, kHornSegments));
    }
  }
  return cut;
}

TriMesh minus(const TriMesh& a, const TriMesh& b) {
  return b.triangles.empty() ? a : mesh_difference(a, b);
}

TriMesh plate_layer(const LinkPlan& plan, double z0, double z1, Seating seating, const ChassisParams& c) {
  return stack_part(plan, footprint_solid(plan, z0, z1, c), servo_cutters(plan, z0, z1), z0, z1, seating,
                    c.screw_hole_diameter, c);
}

}  // namespace

TriMesh alignment_rings(const LinkPlan& plan, double z1, const ChassisParams& c) {
  TriMesh rings;
  // A vertex ring at z1 too: the union then meets the face along existing
  // edges instead of constructing (and rounding) crossing points.
  for (Vec2 s : plan.rings) {
    const std::vector<Vec2> circle = circle_points(s, ring_radius(c), kRingSegments);
    append(rings, loft_mesh({{circle, z1 - c.ring_height}, {circle, z1}, {circle, z1 + c.ring_height}}));
  }
  return rings;
}

TriMesh stack_part(const LinkPlan& plan, TriMesh solid, TriMesh cut, double z0, double z1, Seating seating,
                   double hole_diameter, const ChassisParams& c) {
  double top = z1;
  if (seating.rings_on_top && !plan.rings.empty()) {
    solid = mesh_union(solid, alignment_rings(plan, z1, c));
    top += c.ring_height;
  }
  if (seating.counterbores && !plan.rings.empty()) {
    TriMesh bores;
    for (Vec2 s : plan.rings)
      append(bores, hole_cutter(s, counterbore_radius(c), z0 - kOvershoot, z0 + c.ring_height + c.ring_headroom,
                                kRingSegments));
    solid = mesh_difference(solid, bores);
  }
  append(cut, screw_holes(plan, z0 - kOvershoot, top + kOvershoot, hole_diameter, c));
  return minus(solid, cut);
}

TriMesh footprint_solid(const LinkPlan& plan, double z0, double z1, const ChassisParams&) {
  const TriMesh solid = prism_mesh(union_of_convex(footprint_pieces(plan)), z0, z1);
  TriMesh disks;
  for (const Keepout& k : plan.keepouts)
    append(disks,
           hole_cutter(k.centre, k.radius, z0 - kOvershoot, z1 + kOvershoot, kKeepoutSegments));
  return minus(solid, disks);
}

TriMesh bottom_panel_mesh(const ChassisLayout& lay, const LinkPlan& plan, const ChassisParams& c) {
  return flange_cover_mesh(lay, plan, kMiddleLayer, c);
}

TriMesh flange_cover_mesh(const ChassisLayout& lay, const LinkPlan& plan, Seating seating,
                          const ChassisParams& c) {
  const double z0 = plan.z.chassis_top, z1 = plan.z.bottom_top;
  TriMesh panel = footprint_solid(plan, z0, z1, c);
  // One convex recess over every scale flange (footprint plus overhang, 0.2 mm
  // clear), kept 1 mm inside the outline and off the screws and keep-outs so
  // no cut grazes another.
  std::vector<Vec2> corners;
  const double hx = lay.slot_length / 2 - c.slot_clearance + c.scale_flange_overhang + 0.2e-3;
  const double hy = lay.slot_width / 2 - c.slot_clearance + c.scale_flange_overhang + 0.2e-3;
  for (const Slot& s : lay.slots)
    for (Vec2 q : placed_rectangle(-hx, hx, -hy, hy, s.angle, s.centre)) corners.push_back(q);
  std::vector<Vec2> recess = corners.empty() ? corners : convex_hull(corners);
  if (!recess.empty()) {
    recess = intersect_convex(recess, inset_convex(plan.outline, 1e-3));
    recess = clear_of_screws(std::move(recess), plan, c.boss_radius);
    const Vec2 centroid = outline_centre(plan);
    for (const Keepout& k : plan.keepouts) {
      const Vec2 n = (1.0 / norm(centroid - k.centre)) * (centroid - k.centre);
      recess = clip_half_plane(recess, k.centre + (k.radius + 1e-3) * n, -1.0 * n);
    }
  }
  if (recess.size() >= 3)
    panel = mesh_difference(panel, prism_mesh(drop_collinear(recess, 1e-5), z0 - kOvershoot,
                                              z0 + c.scale_flange + 0.2e-3));
  return stack_part(plan, std::move(panel), servo_cutters(plan, z0, z1), z0, z1, seating,
                    c.screw_hole_diameter, c);
}

TriMesh body_mesh(const LinkPlan& plan, const ChassisParams& c) {
  const double z0 = plan.z.bottom_top, z1 = plan.z.body_top;
  TriMesh cut = servo_cutters(plan, z0, z1);
  if (!plan.cavity.empty()) append(cut, prism_mesh(plan.cavity, z0 - kOvershoot, z1 + kOvershoot));
  return stack_part(plan, footprint_solid(plan, z0, z1, c), std::move(cut), z0, z1, kMiddleLayer,
                    c.screw_hole_diameter, c);
}

TriMesh upper_panel_mesh(const LinkPlan& plan, const ChassisParams& c) {
  return plate_layer(plan, plan.z.body_top, plan.z.upper_top, kMiddleLayer, c);
}

TriMesh top_cover_mesh(const LinkPlan& plan, const ChassisParams& c) {
  return plate_layer(plan, plan.z.upper_top, plan.z.top, kTopLayer, c);
}

TriMesh servo_cap_mesh(const LinkPlan& plan, int k, const ChassisParams& c) {
  const ServoCap& sc = plan.caps[k];
  const double z0 = plan.z.top, z1 = plan.cap_top;
  const double case_top = plan.z.servo_bottom + lx16a::kCaseHeight + c.servo_clearance;
  TriMesh cap = prism_mesh(union_of_convex(sc.pieces), z0, z1);
  TriMesh disks;  // the keep-outs, as the stack below has them
  for (const Keepout& out : plan.keepouts)
    append(disks, hole_cutter(out.centre, out.radius, z0 - kOvershoot, z1 + kOvershoot, kKeepoutSegments));
  cap = minus(cap, disks);
  TriMesh cut;  // the case pockets and the screws' holes: disjoint
  if (case_top > z0 + 0.1e-3)
    for (int s : sc.seats) append(cut, prism_mesh(plan.seats[s].pocket, z0 - kOvershoot, case_top));
  for (Vec2 s : sc.screws)
    append(cut, hole_cutter(s, c.screw_hole_diameter / 2, z0 - kOvershoot, z1 + kOvershoot, c.hole_segments));
  cap = minus(cap, cut);
  // Horn holes one by one: two servos side by side may leave them overlapping.
  for (int s : sc.seats)
    cap = mesh_difference(cap, hole_cutter(plan.seats[s].axis, lx16a::kHornDiameter / 2 + 0.5e-3, z0 - kOvershoot,
                                           z1 + kOvershoot, kHornSegments));
  return cap;
}

TriMesh horn_adapter_mesh(const Project& project, const RobotPlan& plan, int joint,
                          const ChassisParams& c) {
  const Joint& j = project.joints[joint];
  const double z0 = plan.links[j.parent].z.horn_top, z1 = z0 + c.adapter_thickness;
  const Vec2 axis = j.child_anchor;
  const std::vector<Vec2> screws = adapter_screws(project, plan, joint);
  std::vector<Vec2> pts = circle_points(axis, lx16a::kHornDiameter / 2 + 1.5e-3, 48);
  for (Vec2 s : screws)
    for (Vec2 q : circle_points(s, c.boss_radius + 1e-3, 24)) pts.push_back(q);
  const TriMesh adapter = prism_mesh(drop_collinear(convex_hull(pts), 1e-5), z0, z1);
  // Horn screws: the 17 mm pair along the child's axis.
  const double heading =
      std::atan2(plan.joints[joint].child_axis.y, plan.joints[joint].child_axis.x);
  TriMesh holes;
  for (const auto& h : lx16a::horn_holes())
    append(holes, hole_cutter(axis + rotate(Vec2{h[0], h[1]}, heading), c.horn_hole_diameter / 2,
                              z0 - kOvershoot, z1 + kOvershoot, c.hole_segments));
  append(holes, hole_cutter(axis, c.horn_centre_hole / 2, z0 - kOvershoot, z1 + kOvershoot, 32));
  for (Vec2 s : screws)
    append(holes, hole_cutter(s, c.screw_hole_diameter / 2, z0 - kOvershoot, z1 + kOvershoot,
                              c.hole_segments));
  return mesh_difference(adapter, holes);
}

std::vector<TriMesh> adapter_spacers(const Project& project, const RobotPlan& plan, int joint,
                                     const ChassisParams& c) {
  const Joint& j = project.joints[joint];
  const LinkPlan& child = plan.links[j.child];
  const double z1 = plan.links[j.parent].z.horn_top;
  std::vector<TriMesh> out;
  for (Vec2 s : adapter_screws(project, plan, joint)) {
    // On the top cover, or on the child's servo cap.
    const double z0 = contains_point(child.cap_screws, s) ? child.cap_top : child.z.top;
    if (z1 - z0 < 0.2e-3) continue;
    out.push_back(mesh_difference(cylinder_mesh(s, c.boss_radius, z0, z1, 24),
                                  hole_cutter(s, c.screw_hole_diameter / 2, z0 - kOvershoot,
                                              z1 + kOvershoot, c.hole_segments)));
  }
  return out;
}

TriMesh seated_servo_case(const ServoSeat& seat, const StackLevels& z) {
  const TriMesh box = box_mesh(
      {-lx16a::kAxisToNearEnd, -lx16a::kCaseWidth / 2, 0.0},
      {lx16a::kCaseLength - lx16a::kAxisToNearEnd, lx16a::kCaseWidth / 2, lx16a::kCaseHeight});
  return transformed(box, seat.heading, {seat.axis.x, seat.axis.y, z.servo_bottom});
}

}  // namespace squama::fab
