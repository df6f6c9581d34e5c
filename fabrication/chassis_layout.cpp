#include "fabrication/chassis_layout.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/util/angles.h"
#include "engine/util/user_error.h"
#include "fabrication/keyed_outline.h"

namespace squama::fab {

namespace {

constexpr double kHoleWall = 0.8e-3;  // material between a screw hole and the plate edge

[[noreturn]] void fail_link(const Project& p, int link, const std::string& why) {
  const Link& l = p.links[link];
  throw_user_error(p.source_file, l.line, "link '" + l.name + "'", why);
}

std::vector<Mount> place_mounts(const Project& p, int link, const ChassisParams& c) {
  const Link& l = p.links[link];
  const double hole_r = c.mount_hole_diameter / 2;
  const double max_x = l.length / 2 - c.mount_inset;
  const double max_y = l.width / 2 - c.mount_hole_spacing / 2 - hole_r - kHoleWall;
  std::vector<Mount> mounts;
  for (int j = 0; j < static_cast<int>(p.joints.size()); ++j) {
    const Joint& joint = p.joints[j];
    if (joint.parent != link && joint.child != link) continue;
    if (max_x < 0 || max_y < 0)
      fail_link(p, link,
                fmt::format("{:.1f} x {:.1f} mm is too small for the servo mount of joint '{}' "
                            "(needs at least {:.1f} x {:.1f} mm)",
                            l.length * 1e3, l.width * 1e3, joint.name, 2 * c.mount_inset * 1e3,
                            (c.mount_hole_spacing + c.mount_hole_diameter + 2 * kHoleWall) * 1e3));
    Mount m;
    m.joint = j;
    m.anchor = joint.parent == link ? joint.parent_anchor : joint.child_anchor;
    m.centre = {std::clamp(m.anchor.x, -max_x, max_x), std::clamp(m.anchor.y, -max_y, max_y)};
    m.holes = {m.centre + Vec2{0, -c.mount_hole_spacing / 2}, m.centre + Vec2{0, c.mount_hole_spacing / 2}};
    for (const Mount& other : mounts) {
      if (norm(other.centre - m.centre) < c.mount_hole_diameter + kHoleWall)
        fail_link(p, link,
                  fmt::format("the servo mounts of joints '{}' and '{}' overlap; the link is too "
                              "short ({:.1f} mm) for both",
                              p.joints[other.joint].name, joint.name, l.length * 1e3));
    }
    mounts.push_back(m);
  }
  return mounts;
}

struct Fit {
  std::vector<Slot> slots;
  int grid = 0, edge = 0, mount = 0;
};

Fit fit_grid(const ChassisLayout& lay, Vec2 phase, const ChassisParams& c) {
  const double px = lay.slot_length + c.slot_web, py = lay.slot_width + c.slot_web;
  const double reach = std::hypot(lay.length, lay.width) / 2;
  const int ni = static_cast<int>(std::ceil(reach / px)) + 1;
  const int nj = static_cast<int>(std::ceil(reach / py)) + 1;
  const double ex = lay.length / 2 - c.edge_margin, ey = lay.width / 2 - c.edge_margin;
  Fit fit;
  for (int j = -nj; j <= nj; ++j) {
    for (int i = -ni; i <= ni; ++i) {
      const Slot s{rotate(Vec2{phase.x + i * px, phase.y + j * py}, lay.orientation), lay.orientation};
      if (std::abs(s.centre.x) > lay.length / 2 || std::abs(s.centre.y) > lay.width / 2) continue;
      ++fit.grid;
      // The outline and the shrunk plate are convex: the outline is inside iff its corners are.
      const std::vector<Vec2> outline = slot_outline(lay, s);
      bool inside = true;
      for (Vec2 w : outline) inside = inside && std::abs(w.x) <= ex && std::abs(w.y) <= ey;
      if (!inside) {
        ++fit.edge;
        continue;
      }
      bool clear = true;
      for (const Mount& m : lay.mounts) clear = clear && distance_to_convex(outline, m.centre) >= c.mount_keepout;
      if (!clear) {
        ++fit.mount;
        continue;
      }
      fit.slots.push_back(s);
    }
  }
  return fit;
}

}  // namespace

ChassisLayout layout_chassis(const Project& project, int link, double orientation,
                             const ScaleType& scale, const ChassisParams& params) {
  const Link& l = project.links[link];
  ChassisLayout lay;
  lay.link = link;
  lay.length = l.length;
  lay.width = l.width;
  lay.thickness = params.plate_thickness;
  lay.orientation = wrap_two_pi(orientation);
  lay.slot_length = scale.footprint_length_mm * 1e-3 + 2 * params.slot_clearance;
  lay.slot_width = scale.footprint_width_mm * 1e-3 + 2 * params.slot_clearance;
  if (params.key_chamfer >= std::min(scale.footprint_length_mm, scale.footprint_width_mm / 2) * 1e-3)
    throw_user_error(scale.source_file, 0, "footprint_mm",
                     fmt::format("[{}, {}] is too small for the {:.1f} mm key chamfers of a slot; "
                                 "need a length above {:.1f} mm and a width above {:.1f} mm",
                                 scale.footprint_length_mm, scale.footprint_width_mm,
                                 params.key_chamfer * 1e3, params.key_chamfer * 1e3,
                                 2 * params.key_chamfer * 1e3));
  lay.slot_chamfer = offset_chamfer(params.key_chamfer, params.slot_clearance);
  lay.mounts = place_mounts(project, link, params);

  const double px = lay.slot_length + params.slot_web, py = lay.slot_width + params.slot_web;
  Fit best;
  bool first = true;
  for (Vec2 phase : {Vec2{0, 0}, Vec2{px / 2, 0}, Vec2{0, py / 2}, Vec2{px / 2, py / 2}}) {
    Fit f = fit_grid(lay, phase, params);
    if (first || f.slots.size() > best.slots.size()) best = std::move(f);
    first = false;
  }
  if (best.slots.empty())
    fail_link(project, link,
              fmt::format("no scale slot fits: the {:.1f} x {:.1f} mm plate at orientation {:.1f} "
                          "deg cannot hold one {:.1f} x {:.1f} mm slot ('{}' footprint plus "
                          "clearance) {:.1f} mm inside its edge and {:.1f} mm from the servo mounts; "
                          "make the link larger or use a smaller scale",
                          l.length * 1e3, l.width * 1e3, rad_to_deg(lay.orientation),
                          lay.slot_length * 1e3, lay.slot_width * 1e3, scale.id,
                          params.edge_margin * 1e3, params.mount_keepout * 1e3));
  lay.slots = std::move(best.slots);
  lay.grid_slots = best.grid;
  lay.dropped_edge = best.edge;
  lay.dropped_mount = best.mount;
  return lay;
}

std::vector<Vec2> slot_outline(const ChassisLayout& lay, const Slot& slot) {
  return placed_outline(keyed_outline(lay.slot_length, lay.slot_width, lay.slot_chamfer), slot.centre,
                        slot.angle);
}

}  // namespace squama::fab
