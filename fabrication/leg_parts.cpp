#include "fabrication/leg_parts.h"

#include "fabrication/link_stack.h"
#include "fabrication/lx16a.h"
#include "fabrication/mesh_boolean.h"
#include "fabrication/mesh_primitives.h"

namespace squama::fab {

namespace {

constexpr double kOvershoot = 1e-3;  // cutters pass through the faces they cut
constexpr int kHornSegments = 48;
constexpr double kCableHoleRadius = 4e-3;
constexpr double kCableWindowHalfY = 6e-3;  // in the cradle's far end, under the roof
constexpr double kCableWindowHeight = 10e-3;
constexpr double kTrayScrewDepth = 8e-3;      // the lid screws' tapped holes in the tray's bosses
constexpr double kRetainerScrewDepth = 6e-3;  // the retainer's, in the cradle's bosses
constexpr double kFlangeScrewDepth = 3.5e-3;  // the floor screws', up into the flange
constexpr double kHornCounterbore = 2e-3;     // the horn screws' heads, in the cover's underside
constexpr double kHornHeadRadius = 2.1e-3;

TriMesh in_body_frame(const TriMesh& servo_frame, const LegPlan& leg) {
  return transformed(servo_frame, leg.heading, {leg.axis.x, leg.axis.y, 0.0});
}

TriMesh holes(const std::vector<Vec2>& at, double radius, double z0, double z1,
              const ChassisParams& c) {
  TriMesh h;
  for (Vec2 s : at) append(h, hole_cutter(s, radius, z0, z1, c.hole_segments));
  return h;
}

}  // namespace

TriMesh body_tray_mesh(const Link& b, const LeggedPlan& plan, const ChassisParams& c) {
  const BodyPlan& bp = plan.body;
  const double hx = 0.5 * b.length, hy = 0.5 * b.width, z0 = -0.5 * b.height,
               z1 = 0.5 * b.height - bp.lid;
  TriMesh tray = mesh_difference(box_mesh({-hx, -hy, z0}, {hx, hy, z1}),
                                 box_mesh({-hx + bp.wall, -hy + bp.wall, z0 + bp.floor},
                                          {hx - bp.wall, hy - bp.wall, z1 + kOvershoot}));
  TriMesh bosses;
  for (Vec2 s : bp.lid_screws)
    append(bosses, cylinder_mesh(s, bp.boss_radius, z0 + 0.5 * bp.floor, z1, 24));
  tray = mesh_union(tray, bosses);
  TriMesh cut =
      holes(bp.lid_screws, 0.5 * c.screw_tap_diameter, z1 - kTrayScrewDepth, z1 + kOvershoot, c);
  for (const LegPlan& leg : plan.legs) {
    append(cut, holes(leg.flange_screws, 0.5 * c.screw_hole_diameter, z0 - kOvershoot,
                      z0 + bp.floor + kOvershoot, c));
    append(cut, hole_cutter(leg.cable_hole, kCableHoleRadius, z0 - kOvershoot,
                            z0 + bp.floor + kOvershoot, 32));
  }
  return mesh_difference(tray, cut);
}

TriMesh body_lid_mesh(const Link& b, const LeggedPlan& plan, const ChassisParams& c) {
  const double hx = 0.5 * b.length, hy = 0.5 * b.width, z1 = 0.5 * b.height,
               z0 = z1 - plan.body.lid;
  return mesh_difference(box_mesh({-hx, -hy, z0}, {hx, hy, z1}),
                         holes(plan.body.lid_screws, 0.5 * c.screw_hole_diameter, z0 - kOvershoot,
                               z1 + kOvershoot, c));
}

TriMesh leg_mesh(const Link& b, const LegPlan& leg, const ChassisParams& c) {
  const double bottom = -0.5 * b.height;
  // The cradle in the servo frame: its box and the retainer screws' bosses,
  // less the pocket (open below), the screw holes and the cable window.
  TriMesh cradle = prism_mesh(leg.cradle, leg.case_top, leg.roof_top);
  TriMesh bosses;
  for (Vec2 s : leg.retainer_screws)
    append(bosses, cylinder_mesh(s, 3e-3, leg.case_top, leg.roof_top, 24));
  cradle = mesh_union(cradle, bosses);
  TriMesh cut = prism_mesh(leg.pocket, leg.case_top - kOvershoot, leg.roof);
  append(cut, holes(leg.retainer_screws, 0.5 * c.screw_tap_diameter, leg.case_top - kOvershoot,
                    leg.case_top + kRetainerScrewDepth, c));
  cradle = mesh_difference(cradle, cut);
  // The window reaches into the pocket: a cut of its own (batched cutters must be disjoint).
  const double far = leg.pocket[1].x;  // placed_rectangle: (x1, y0) second
  cradle = mesh_difference(
      cradle, box_mesh({far - kOvershoot, -kCableWindowHalfY, leg.roof - kCableWindowHeight},
                       {leg.cradle[1].x + kOvershoot, kCableWindowHalfY, leg.roof - 1e-3}));
  cradle = in_body_frame(cradle, leg);
  // The strut from inside the roof to inside the flange, and the flange.
  const double roof_mid = 0.5 * (leg.roof + leg.roof_top),
               flange_mid = 0.5 * (leg.flange_bottom + bottom);
  TriMesh leg_solid =
      mesh_union(cradle, loft_mesh({{leg.strut_bottom, roof_mid}, {leg.strut_top, flange_mid}}));
  leg_solid = mesh_union(leg_solid, prism_mesh(leg.flange, leg.flange_bottom, bottom));
  return mesh_difference(leg_solid, holes(leg.flange_screws, 0.5 * c.screw_tap_diameter,
                                          bottom - kFlangeScrewDepth, bottom + kOvershoot, c));
}

TriMesh retainer_mesh(const LegPlan& leg, const ChassisParams& c) {
  const double z1 = leg.case_top, z0 = z1 - leg.retainer_thickness;
  TriMesh cut = hole_cutter({0.0, 0.0}, leg.horn_hole_radius, z0 - kOvershoot, z1 + kOvershoot,
                            kHornSegments);
  append(cut, holes(leg.retainer_screws, 0.5 * c.screw_hole_diameter, z0 - kOvershoot,
                    z1 + kOvershoot, c));
  return in_body_frame(mesh_difference(prism_mesh(leg.retainer, z0, z1), cut), leg);
}

TriMesh board_cover_mesh(const ChassisLayout& lay, const BoardPlan& board, const ChassisParams& c) {
  const StackLevels& z = board.plan.z;
  TriMesh cover = flange_cover_mesh(lay, board.plan, kTopLayer, c);
  cover = mesh_union(
      cover, cylinder_mesh(board.axis, board.boss_radius, z.top - 1e-3, z.horn_top, kHornSegments));
  TriMesh cut = hole_cutter(board.axis, 0.5 * c.horn_centre_hole, z.chassis_top - kOvershoot,
                            z.horn_top + kOvershoot, 32);
  TriMesh heads;  // coaxial with the holes: a second cut (batched cutters must be disjoint)
  for (const auto& h : lx16a::horn_holes()) {
    const Vec2 at = board.axis + Vec2{h[0], h[1]};
    append(cut, hole_cutter(at, 0.5 * c.horn_hole_diameter, z.chassis_top - kOvershoot,
                            z.horn_top + kOvershoot, c.hole_segments));
    append(heads, hole_cutter(at, kHornHeadRadius, z.chassis_top - kOvershoot,
                              z.chassis_top + kHornCounterbore, c.hole_segments));
  }
  return mesh_difference(mesh_difference(cover, cut), heads);
}

TriMesh legged_servo_case(const LegPlan& leg) {
  const TriMesh box = box_mesh({-lx16a::kAxisToNearEnd, -0.5 * lx16a::kCaseWidth, leg.case_top},
                               {lx16a::kCaseLength - lx16a::kAxisToNearEnd, 0.5 * lx16a::kCaseWidth,
                                leg.case_top + lx16a::kCaseHeight});
  return in_body_frame(box, leg);
}

TriMesh legged_horn(const LegPlan& leg) {
  return in_body_frame(cylinder_mesh({0.0, 0.0}, 0.5 * lx16a::kHornDiameter, leg.horn_face,
                                     leg.case_top, kHornSegments),
                       leg);
}

TriMesh seated_upside_down(const TriMesh& servo, const LegPlan& leg) {
  TriMesh m = servo;
  const double bottom_face = leg.case_top + lx16a::kCaseHeight;
  for (auto& p : m.vertices) p = {p[0], -p[1], bottom_face - p[2]};  // 180 deg about x
  return in_body_frame(m, leg);
}

}  // namespace squama::fab
