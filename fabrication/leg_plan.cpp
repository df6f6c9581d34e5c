#include "fabrication/leg_plan.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/model/rest_pose.h"
#include "engine/util/user_error.h"
#include "fabrication/convex_polygon.h"
#include "fabrication/keyed_outline.h"
#include "fabrication/lx16a.h"
#include "fabrication/mesh_primitives.h"

namespace squama::fab {

namespace {

constexpr double kCradleWall = 2.5e-3;  // round the case's pocket
constexpr double kRoof = 3e-3;          // over the case's bottom face (it carries the body)
constexpr double kBossOffset = 2e-3;  // retainer screw centres, diagonally off the pocket's corners
constexpr double kCornerBoss = 3e-3;  // their bosses' radius
constexpr double kRetainer =
    2e-3;  // the retainer plate, between the case's top face and the horn face
constexpr double kFlangeHalfT = 15e-3;  // the flange: 30 mm across the leg
constexpr double kFlangeHalfU = 8e-3;   // and 16 mm along it
constexpr double kFlangeThickness = 4e-3;
constexpr double kFlangeScrewT = 11e-3;  // its four screws
constexpr double kFlangeScrewU = 4.5e-3;
constexpr double kStrutHalfT = 12e-3;  // the strut's section: 24 x 10 mm
constexpr double kStrutHalfU = 5e-3;
constexpr double kMinStrut = 5e-3;  // least strut between the cradle's top and the flange
constexpr double kHornSeat = 3e-3;  // the cover's boss under the horn
constexpr double kMinCover =
    3e-3;  // the cover under it (holds the scale flanges, seats the horn screws)
constexpr double kHornSeatRadius = 12.4e-3;
constexpr double kTrayBoss = 3.5e-3;  // the tray's corner bosses (lid screws)
constexpr double kMinBay = 10e-3;     // inside the tray, floor to lid
constexpr double kBossInWall = 1e-3;  // the bosses reach into both walls at their corner

double mm(double m) {
  return m * 1e3;
}

}  // namespace

bool is_legged(const Project& project) {
  return first_hinge_with_height(project) != nullptr;
}

LeggedPlan plan_legged(const Project& p, const ChassisParams& c) {
  const std::string& file = p.source_file;
  LeggedPlan out;
  if (p.joints.empty())
    throw_user_error(file, 0, "joint", "a robot on legs needs at least one joint");
  const int body = p.joints.front().parent;
  const Link& b = p.links[body];
  for (const Joint& j : p.joints) {
    if (j.parent_anchor_z == 0.0 && j.child_anchor_z == 0.0)
      throw_user_error(
          file, j.line, "joint '" + j.name + "'.parent_anchor",
          "this robot hangs boards on legs (joint '" + first_hinge_with_height(p)->name +
              "' has a height) but this hinge has none: fabricate builds either links side by "
              "side on the ground or boards on legs under one body, not both");
    if (j.parent != body)
      throw_user_error(
          file, j.line, "joint '" + j.name + "'.parent",
          fmt::format("the legs hang from one body, link '{}' (joint '{}'); link '{}' is another",
                      b.name, p.joints.front().name, p.links[j.parent].name));
    for (const Joint& k : p.joints)
      if (k.parent == j.child)
        throw_user_error(file, j.line, "joint '" + j.name + "'.child",
                         fmt::format("link '{}' drives joint '{}'; a board on a leg ends the chain",
                                     p.links[j.child].name, k.name));
  }
  for (int i = 0; i < static_cast<int>(p.links.size()); ++i) {
    bool placed = i == body;
    for (const Joint& j : p.joints) placed = placed || j.child == i;
    if (!placed)
      throw_user_error(file, p.links[i].line, "link '" + p.links[i].name + "'",
                       fmt::format("on a robot on legs every link is the body ('{}') or a board hung from it",
                                   b.name));
  }
  const double bottom = -0.5 * b.height;
  out.body = {body, c.panel_thickness, c.body_wall, c.panel_thickness, {}, kTrayBoss};
  if (b.height < out.body.floor + out.body.lid + kMinBay)
    throw_user_error(
        file, b.line, "link '" + b.name + "'.height",
        fmt::format("{:.1f} mm is too low for the body's tray: floor, lid and a {:.0f} mm bay "
                    "need {:.1f} mm",
                    mm(b.height), mm(kMinBay), mm(out.body.floor + out.body.lid + kMinBay)));
  const double in_x = 0.5 * b.length - out.body.wall, in_y = 0.5 * b.width - out.body.wall;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      out.body.lid_screws.push_back(
          {sx * (in_x - kTrayBoss + kBossInWall), sy * (in_y - kTrayBoss + kBossInWall)});

  const double cl = c.servo_clearance;
  const double x0 = -lx16a::kAxisToNearEnd - cl,
               x1 = lx16a::kCaseLength - lx16a::kAxisToNearEnd + cl;
  const double y0 = 0.5 * lx16a::kCaseWidth + cl;
  for (int ji = 0; ji < static_cast<int>(p.joints.size()); ++ji) {
    const Joint& j = p.joints[ji];
    const Link& board = p.links[j.child];
    const std::string where = "joint '" + j.name + "'";
    LegPlan leg;
    leg.joint = ji;
    leg.axis = j.parent_anchor;
    if (j.parent_anchor_z >= bottom)
      throw_user_error(
          file, j.line, where + ".parent_anchor",
          fmt::format("a leg hangs below its body: the third value ({:.1f} mm) must be below link "
                      "'{}''s bottom face ({:.1f} mm)",
                      mm(j.parent_anchor_z), b.name, mm(bottom)));
    leg.horn_face = j.parent_anchor_z - j.child_anchor_z + 0.5 * board.height;
    leg.case_top = leg.horn_face + lx16a::kHornProud;
    leg.roof = leg.case_top + lx16a::kCaseHeight + cl;
    leg.roof_top = leg.roof + kRoof;
    leg.flange_bottom = bottom - kFlangeThickness;
    if (leg.roof_top > leg.flange_bottom - kMinStrut)
      throw_user_error(
          file, j.line, where + ".parent_anchor",
          fmt::format(
              "the board's top is {:.1f} mm below link '{}''s bottom face; the upside-down servo "
              "({:.0f} mm to its horn face), its cradle and the leg's flange need {:.1f} mm",
              mm(bottom - leg.horn_face), b.name, mm(lx16a::kTotalHeight),
              mm(leg.roof_top + kMinStrut + kFlangeThickness - leg.horn_face)));
    const double r = norm(leg.axis);
    const Vec2 u = r > 1e-9 ? (-1.0 / r) * leg.axis : Vec2{1.0, 0.0};  // toward the body's centre
    const Vec2 t{u.y, -u.x};                                           // t x u = +z
    leg.heading = std::atan2(u.y, u.x);
    leg.pocket = placed_rectangle(x0, x1, -y0, y0, 0.0, {});
    leg.cradle = placed_rectangle(x0 - kCradleWall, x1 + kCradleWall, -y0 - kCradleWall,
                                  y0 + kCradleWall, 0.0, {});
    leg.retainer_screws = {{x0 - kBossOffset, -y0 - kBossOffset},
                           {x1 + kBossOffset, -y0 - kBossOffset},
                           {x1 + kBossOffset, y0 + kBossOffset},
                           {x0 - kBossOffset, y0 + kBossOffset}};
    std::vector<Vec2> hull = leg.cradle;
    for (Vec2 s : leg.retainer_screws)
      for (Vec2 q : circle_points(s, kCornerBoss, 24)) hull.push_back(q);
    leg.retainer = convex_hull(hull);
    leg.retainer_thickness = kRetainer;
    leg.horn_hole_radius = 0.5 * lx16a::kHornDiameter + 0.5e-3;
    // The flange: as near the cradle as the body's floor allows, inside its walls.
    const Vec2 cradle_centre = leg.axis + 0.5 * (x0 + x1) * u;
    const double hx = std::abs(t.x) * kFlangeHalfT + std::abs(u.x) * kFlangeHalfU;
    const double hy = std::abs(t.y) * kFlangeHalfT + std::abs(u.y) * kFlangeHalfU;
    if (hx > in_x || hy > in_y)
      throw_user_error(
          file, b.line, "link '" + b.name + "'",
          fmt::format("{:.1f} x {:.1f} mm is too small for {}'s leg flange ({:.0f} x {:.0f} mm "
                      "inside the tray's walls)",
                      mm(b.length), mm(b.width), where, mm(2 * kFlangeHalfT),
                      mm(2 * kFlangeHalfU)));
    const Vec2 f{std::clamp(cradle_centre.x, -in_x + hx, in_x - hx),
                 std::clamp(cradle_centre.y, -in_y + hy, in_y - hy)};
    auto local_rect = [&](Vec2 centre, double half_t, double half_u) {
      return std::vector<Vec2>{centre - half_t * t - half_u * u, centre + half_t * t - half_u * u,
                               centre + half_t * t + half_u * u, centre - half_t * t + half_u * u};
    };
    // t x u = +z: counter-clockwise in this order.
    leg.flange = local_rect(f, kFlangeHalfT, kFlangeHalfU);
    for (double st : {-1.0, 1.0})
      for (double su : {-1.0, 1.0})
        leg.flange_screws.push_back(f + st * kFlangeScrewT * t + su * kFlangeScrewU * u);
    leg.strut_bottom = local_rect(cradle_centre, kStrutHalfT, kStrutHalfU);
    leg.strut_top = local_rect(f, kStrutHalfT, kStrutHalfU);
    leg.cable_hole = f + (kFlangeHalfU + 6e-3) * u;
    for (const LegPlan& other : out.legs) {
      auto placed = [](const LegPlan& l) {
        std::vector<Vec2> q;
        for (Vec2 v : l.retainer) q.push_back(l.axis + rotate(v, l.heading));
        return q;
      };
      if (!intersect_convex(placed(leg), placed(other)).empty() ||
          !intersect_convex(leg.flange, other.flange).empty())
        throw_user_error(file, j.line, where + ".parent_anchor",
                         fmt::format("its leg would overlap joint '{}''s: move the hinges apart",
                                     p.joints[other.joint].name));
    }
    out.legs.push_back(leg);

    BoardPlan bp;
    bp.link = j.child;
    bp.joint = ji;
    bp.axis = j.child_anchor;
    bp.boss_radius = kHornSeatRadius;
    bp.bottom_z = leg.horn_face - board.height;
    const double need = c.plate_thickness + kMinCover + kHornSeat;
    if (board.height < need - 1e-12)
      throw_user_error(
          file, board.line, "link '" + board.name + "'.height",
          fmt::format("{:.1f} mm is too thin for a board on a leg: its chassis, cover and the "
                      "horn's seat need {:.1f} mm",
                      mm(board.height), mm(need)));
    LinkPlan& lp = bp.plan;
    lp.link = j.child;
    lp.outline = placed_rectangle(-0.5 * board.length, 0.5 * board.length, -0.5 * board.width,
                                  0.5 * board.width, 0.0, {});
    const double sx = 0.5 * board.length - c.screw_inset, sy = 0.5 * board.width - c.screw_inset;
    lp.screws = {{-sx, -sy}, {sx, -sy}, {sx, sy}, {-sx, sy}};
    lp.rings = lp.screws;
    lp.z.chassis_top = c.plate_thickness;
    lp.z.bottom_top = lp.z.body_top = lp.z.upper_top = lp.z.top = board.height - kHornSeat;
    lp.z.horn_top = board.height;
    const std::vector<Vec2> room = inset_convex(lp.outline, kHornSeatRadius);
    if (room.empty() || !inside_convex(room, bp.axis, 1e-9))
      throw_user_error(
          file, j.line, where + ".child_anchor",
          fmt::format("the hinge must lie on board '{}' with {:.1f} mm to spare round it for the "
                      "horn's seat",
                      board.name, mm(kHornSeatRadius)));
    for (Vec2 s : lp.screws)
      if (norm(s - bp.axis) < kHornSeatRadius + c.boss_radius)
        throw_user_error(
            file, j.line, where + ".child_anchor",
            fmt::format("the horn's seat would cover a corner screw of board '{}': move the hinge "
                        "toward its middle",
                        board.name));
    out.boards.push_back(bp);
  }
  return out;
}

}  // namespace squama::fab
