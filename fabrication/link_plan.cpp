#include "fabrication/link_plan.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/model/rest_pose.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"
#include "fabrication/convex_polygon.h"
#include "fabrication/keyed_outline.h"
#include "fabrication/lx16a.h"
#include "fabrication/mesh_primitives.h"

namespace squama::fab {

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec2 unit(Vec2 v) {
  return (1.0 / norm(v)) * v;
}

// The inward normal of the link's edge nearest the anchor: the servo's long
// side and the wedge's axis point along it, into the link.
Vec2 axis_into_link(const Project& p, int link, Vec2 anchor, const Joint& joint,
                    const char* field) {
  const Link& l = p.links[link];
  if (norm(anchor) < 1e-6)
    throw_user_error(p.source_file, joint.line, std::string("joint '") + joint.name + "' " + field,
                     "sits at the centre of link '" + l.name +
                         "': fabrication puts the servo at a link end, so the anchor must be "
                         "off-centre");
  const double dx = l.length / 2 - std::abs(anchor.x), dy = l.width / 2 - std::abs(anchor.y);
  if (dx <= dy) return {anchor.x > 0 ? -1.0 : 1.0, 0.0};
  return {0.0, anchor.y > 0 ? -1.0 : 1.0};
}

// The wedge with apex `apex` about unit `axis` of half-angle `beta` (< pi/2):
// two half-planes through the apex.
std::vector<Vec2> clip_wedge(std::vector<Vec2> poly, Vec2 apex, Vec2 axis, double beta) {
  if (beta >= kPi / 2) return poly;
  const Vec2 left = rotate(axis, beta), right = rotate(axis, -beta);
  poly = clip_half_plane(poly, apex, Vec2{-left.y, left.x});    // keep the right of `left`
  return clip_half_plane(poly, apex, Vec2{right.y, -right.x});  // keep the left of `right`
}

// Whether direction `phi` lies in the counter-clockwise arc from `start` of length `len`.
bool in_arc(double phi, double start, double len) {
  return wrap_two_pi(phi - start) <= len;
}

// The farthest point of `polygon` (relative to `apex`) whose direction lies in
// the arc, sampled along the boundary every 0.1 mm and at the vertices.
double farthest_in_arc(const std::vector<Vec2>& polygon, Vec2 apex, double start, double len) {
  double r = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i] - apex, b = polygon[(i + 1) % polygon.size()] - apex;
    const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / 1e-4)));
    for (int k = 0; k <= n; ++k) {
      const Vec2 q = a + (static_cast<double>(k) / n) * (b - a);
      if (norm(q) > 1e-12 && in_arc(std::atan2(q.y, q.x), start, len)) r = std::max(r, norm(q));
    }
  }
  return r;
}

JointPlan plan_joint(const Project& p, int j, const ChassisParams& c) {
  const Joint& joint = p.joints[j];
  JointPlan jp;
  jp.joint = j;
  jp.parent_axis = axis_into_link(p, joint.parent, joint.parent_anchor, joint, "parent_anchor");
  jp.child_axis = axis_into_link(p, joint.child, joint.child_anchor, joint, "child_anchor");
  const double theta_p = std::atan2(jp.parent_axis.y, jp.parent_axis.x);
  const double theta_c = std::atan2(jp.child_axis.y, jp.child_axis.x);
  const double span = joint.upper - joint.lower;
  const double d = wrap_two_pi(theta_p - (theta_c + joint.lower));
  const double gap = d <= span ? 0.0 : std::min(d - span, 2 * kPi - d);
  jp.half_angle = gap / 2 - c.wedge_margin;
  if (jp.half_angle < c.min_wedge_half_angle)
    throw_user_error(
        p.source_file, joint.line, "joint '" + joint.name + "' limits_deg",
        fmt::format("[{:.0f}, {:.0f}] lets link '{}' fold within {:.0f} deg of link '{}': the "
                    "printed ends would be wedges under {:.0f} deg; narrow the limits to leave "
                    "at least {:.0f} deg between the links",
                    rad_to_deg(joint.lower), rad_to_deg(joint.upper), p.links[joint.child].name,
                    rad_to_deg(gap), p.links[joint.parent].name,
                    rad_to_deg(2 * c.min_wedge_half_angle),
                    rad_to_deg(2 * (c.min_wedge_half_angle + c.wedge_margin))));
  return jp;
}

ServoSeat make_seat(int joint, Vec2 axis, Vec2 toward_centre, const ChassisParams& c) {
  ServoSeat s;
  s.joint = joint;
  s.axis = axis;
  s.heading = std::atan2(toward_centre.y, toward_centre.x);
  // The envelope's footprint: the case, and the horn disc that is wider and
  // reaches farther behind the axis than the case does.
  const double r = lx16a::kHornDiameter / 2;
  const double x0 = -std::max(lx16a::kAxisToNearEnd, r),
               x1 = lx16a::kCaseLength - lx16a::kAxisToNearEnd;
  const double hw = std::max(lx16a::kCaseWidth / 2, r), e = c.servo_clearance,
               w = c.servo_clearance + c.seat_wall;
  s.pocket = placed_rectangle(x0 - e, x1 + e, -hw - e, hw + e, s.heading, axis);
  s.tab = placed_rectangle(x0 - w, x1 + w, -hw - w, hw + w, s.heading, axis);
  return s;
}

StackLevels stack_levels(const Project& p, int link, const ChassisParams& c) {
  const Link& l = p.links[link];
  StackLevels z;
  z.chassis_top = c.plate_thickness;
  z.bottom_top = z.chassis_top + c.panel_thickness;
  z.top = l.height;
  z.upper_top = z.top - c.panel_thickness;
  z.body_top = z.upper_top - c.panel_thickness;
  if (z.body_top - z.bottom_top < c.min_body_height)
    throw_user_error(
        p.source_file, l.line, "link '" + l.name + "' height",
        fmt::format("{:.1f} mm is too low for the printed stack: chassis {:.1f} + three panels "
                    "of {:.1f} + a body of at least {:.1f} mm need {:.1f} mm",
                    l.height * 1e3, c.plate_thickness * 1e3, c.panel_thickness * 1e3,
                    c.min_body_height * 1e3,
                    (c.plate_thickness + 3 * c.panel_thickness + c.min_body_height) * 1e3));
  z.servo_bottom = std::max(z.bottom_top, z.top - lx16a::kTotalHeight);
  z.horn_top = z.servo_bottom + lx16a::kTotalHeight;
  return z;
}

// Up to four screws, one toward each corner of the outline, where the body has
// material for them: outside the servo pockets and the keep-outs.
std::vector<Vec2> place_screws(const Project& p, const LinkPlan& lp, const ChassisParams& c) {
  const Link& l = p.links[lp.link];
  const std::vector<Vec2> ring = inset_convex(lp.outline, c.screw_inset);
  std::vector<Vec2> cand;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
    const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / 1e-3)));
    for (int k = 0; k < n; ++k) cand.push_back(a + (static_cast<double>(k) / n) * (b - a));
  }
  const double r = c.boss_radius;
  auto usable = [&](Vec2 q) {
    for (const ServoSeat& s : lp.seats)
      if (distance_to_convex(s.pocket, q) < c.screw_hole_diameter / 2 + 1e-3) return false;
    for (const Keepout& k : lp.keepouts)
      if (norm(q - k.centre) < k.radius + r + 0.5e-3) return false;
    return true;
  };
  std::vector<Vec2> screws;
  for (Vec2 dir : {Vec2{1, 1}, Vec2{-1, 1}, Vec2{-1, -1}, Vec2{1, -1}}) {
    const Vec2 d{dir.x * l.length, dir.y * l.width};
    const Vec2* best = nullptr;
    for (const Vec2& q : cand)
      if (usable(q) && (!best || dot(q, d) > dot(*best, d))) best = &q;
    if (!best) continue;
    bool apart = true;
    for (Vec2 s : screws) apart = apart && norm(s - *best) >= 2 * r + 1e-3;
    if (apart) screws.push_back(*best);
  }
  if (screws.size() < 2)
    throw_user_error(p.source_file, l.line, "link '" + l.name + "'",
                     fmt::format("{:.1f} x {:.1f} mm leaves room for {} stack screw(s) beside its "
                                 "servo seats and joint keep-outs; the stack needs two; make the "
                                 "link larger",
                                 l.length * 1e3, l.width * 1e3, screws.size()));
  return screws;
}

std::vector<Vec2> body_cavity(const LinkPlan& lp, const RobotPlan& rp, const ChassisParams& c) {
  std::vector<Vec2> cav = inset_convex(lp.outline, c.body_wall);
  for (const ServoSeat& s : lp.seats) {
    const Vec2 ax = unit(rp.joints[s.joint].parent_axis);
    double reach = 0.0;  // the tab's far end along the servo axis
    for (Vec2 q : s.tab) reach = std::max(reach, dot(q - s.axis, ax));
    cav = clip_half_plane(cav, s.axis + (reach + c.body_wall) * ax, -1.0 * ax);
  }
  for (const Keepout& k : lp.keepouts) {
    const Vec2 ax = rp.joints[k.joint].child_axis;
    cav = clip_half_plane(cav, k.centre + (k.radius + c.body_wall) * ax, -1.0 * ax);
  }
  cav = clear_of_screws(std::move(cav), lp, c.boss_radius);
  if (cav.size() < 3 || polygon_area(cav) < 25e-6) cav.clear();
  return cav;
}

// The stack screws whose counterbores keep ring_margin of material to every
// servo pocket (the cavity and the flange recess stay boss_radius clear of
// every screw already).
std::vector<Vec2> ring_screws(const LinkPlan& lp, const ChassisParams& c) {
  std::vector<Vec2> out;
  for (Vec2 s : lp.screws) {
    bool clear = true;
    for (const ServoSeat& seat : lp.seats)
      clear = clear && distance_to_convex(seat.pocket, s) >= counterbore_radius(c) + c.ring_margin;
    if (clear) out.push_back(s);
  }
  return out;
}

// The servo cap (LinkPlan::cap): pieces, clamping screws and top, or none
// when every case stays under the upper panel's top.
void plan_cap(const Project& p, LinkPlan& lp, const ChassisParams& c) {
  const double case_top = lp.z.servo_bottom + lx16a::kCaseHeight;
  if (lp.seats.empty() || case_top <= lp.z.upper_top + 1e-9) return;
  const Link& l = p.links[lp.link];
  // The roof over the case tops, kept cap_adapter_gap under the horn's face.
  const double floor = std::max(case_top + c.servo_clearance, lp.z.top);
  lp.cap_top = std::min(floor + c.cap_roof, lp.z.horn_top - c.cap_adapter_gap);
  if (lp.cap_top - floor < c.min_cap_roof - 1e-12)
    throw_user_error(p.source_file, l.line, "link '" + l.name + "' height",
                     fmt::format("{:.1f} mm leaves the servo cap's roof {:.1f} mm thick under the horn adapter "
                                 "(at least {:.1f}): the case top stands at {:.1f} mm, the horn face at {:.1f}; "
                                 "make the link lower or taller",
                                 l.height * 1e3, (lp.cap_top - floor) * 1e3, c.min_cap_roof * 1e3, case_top * 1e3,
                                 lp.z.horn_top * 1e3));
  const std::vector<Vec2> inside = inset_convex(lp.outline, 0.3e-3);  // screws stand 4 mm inside
  auto keepout_conflict = [&](const std::vector<Vec2>& piece) -> const Keepout* {
    for (const Keepout& k : lp.keepouts)
      if (distance_to_convex(piece, k.centre) < k.radius) return &k;  // its radius has joint_clearance
    return nullptr;
  };
  // Per seat: its tab, and a reach from the tab's far end (placed_rectangle's
  // corners 1 and 2, pulled 1 mm into the tab so the pieces overlap) out to
  // the nearest pair of stack screws whose reach stays inside the outline
  // (a tab may stick out of it; where no other link's part comes) and out of
  // the joint keep-outs. Where a pair screw also clamps a horn adapter, its
  // spacer stands on the cap.
  std::vector<std::vector<std::vector<Vec2>>> pieces(lp.seats.size());
  std::vector<std::vector<Vec2>> screws(lp.seats.size());
  for (size_t i = 0; i < lp.seats.size(); ++i) {
    const ServoSeat& seat = lp.seats[i];
    const Vec2 back = -1e-3 * Vec2{std::cos(seat.heading), std::sin(seat.heading)};
    const Vec2 far = 0.5 * (seat.tab[1] + seat.tab[2]);
    std::vector<std::pair<size_t, size_t>> pairs;
    for (size_t a = 0; a < lp.screws.size(); ++a)
      for (size_t b = a + 1; b < lp.screws.size(); ++b) pairs.emplace_back(a, b);
    auto cost = [&](const std::pair<size_t, size_t>& q) {
      return norm(lp.screws[q.first] - far) + norm(lp.screws[q.second] - far);
    };
    std::sort(pairs.begin(), pairs.end(), [&](const auto& x, const auto& y) { return cost(x) < cost(y); });
    std::string why;
    for (const auto& [a, b] : pairs) {
      std::vector<Vec2> pts = {seat.tab[1] + back, seat.tab[2] + back};
      for (size_t k : {a, b})
        for (Vec2 q : circle_points(lp.screws[k], c.boss_radius, 24)) pts.push_back(q);
      const std::vector<Vec2> reach = intersect_convex(convex_hull(pts), inside);
      const Keepout* k = keepout_conflict(reach);
      if (reach.size() >= 3 && !k) {
        pieces[i] = {seat.tab, reach};
        screws[i] = {lp.screws[a], lp.screws[b]};
        break;
      }
      if (why.empty() && k)
        why = fmt::format("the nearest pair, ({:.1f}, {:.1f}) and ({:.1f}, {:.1f}) mm, would take it into joint "
                          "'{}''s keep-out ({:.1f} mm around its anchor)",
                          lp.screws[a].x * 1e3, lp.screws[a].y * 1e3, lp.screws[b].x * 1e3, lp.screws[b].y * 1e3,
                          p.joints[k->joint].name, k->radius * 1e3);
    }
    if (pieces[i].empty()) {
      const Joint& joint = p.joints[seat.joint];
      throw_user_error(p.source_file, joint.line, "joint '" + joint.name + "'",
                       fmt::format("the cap that holds this joint's servo down in link '{}' reaches no pair of "
                                   "stack screws inside the link's outline{}; make the link larger or move the "
                                   "anchor",
                                   l.name, why.empty() ? "" : ": " + why));
    }
    // Every other stack screw whose head would land on the cap goes through
    // it too, with a boss of its own.
    for (Vec2 s : lp.screws) {
      const bool listed = contains_point(screws[i], s);
      bool covered = false;
      for (const auto& piece : pieces[i]) covered = covered || distance_to_convex(piece, s) < c.boss_radius;
      if (listed || !covered) continue;
      screws[i].push_back(s);
      pieces[i].push_back(intersect_convex(circle_points(s, c.boss_radius, 24), inside));
    }
  }
  // Seats whose pieces overlap or that share a screw get one cap.
  std::vector<size_t> group(lp.seats.size());
  for (size_t i = 0; i < group.size(); ++i) group[i] = i;
  auto root = [&](size_t i) {
    while (group[i] != i) i = group[i];
    return i;
  };
  for (size_t i = 0; i < lp.seats.size(); ++i)
    for (size_t j = i + 1; j < lp.seats.size(); ++j) {
      bool joined = false;
      for (Vec2 a : screws[i]) joined = joined || contains_point(screws[j], a);
      for (const auto& x : pieces[i])
        for (const auto& y : pieces[j]) {
          const std::vector<Vec2> both = intersect_convex(x, y);
          joined = joined || (both.size() >= 3 && polygon_area(both) > 1e-10);
        }
      if (joined) group[root(j)] = root(i);
    }
  for (size_t i = 0; i < lp.seats.size(); ++i) {
    if (root(i) != i) continue;
    ServoCap cap;
    for (size_t j = 0; j < lp.seats.size(); ++j) {
      if (root(j) != i) continue;
      cap.seats.push_back(static_cast<int>(j));
      for (const auto& piece : pieces[j]) cap.pieces.push_back(piece);
      for (Vec2 s : screws[j])
        if (!contains_point(cap.screws, s)) cap.screws.push_back(s);
    }
    for (Vec2 s : cap.screws) lp.cap_screws.push_back(s);
    lp.caps.push_back(std::move(cap));
  }
}

}  // namespace

std::vector<Vec2> adapter_screws(const Project& project, const RobotPlan& plan, int joint) {
  const Joint& j = project.joints[joint];
  std::vector<Vec2> s = plan.links[j.child].screws;
  std::sort(s.begin(), s.end(),
            [&](Vec2 a, Vec2 b) { return norm(a - j.child_anchor) < norm(b - j.child_anchor); });
  if (s.size() > 2) s.resize(2);
  return s;
}

double ring_radius(const ChassisParams& c) { return c.screw_hole_diameter / 2 + c.ring_wall; }
double counterbore_radius(const ChassisParams& c) { return ring_radius(c) + c.ring_clearance; }

Vec2 outline_centre(const LinkPlan& plan) {
  Vec2 centroid;
  for (Vec2 q : plan.outline) centroid = centroid + (1.0 / plan.outline.size()) * q;
  return centroid;
}

std::vector<Vec2> clear_of_screws(std::vector<Vec2> polygon, const LinkPlan& plan, double distance) {
  const Vec2 centre = outline_centre(plan);
  for (Vec2 s : plan.screws) {
    const Vec2 n = unit(s - centre);
    polygon = clip_half_plane(polygon, s - distance * n, n);
  }
  return polygon;
}

RobotPlan plan_robot(const Project& p, const ChassisParams& c) {
  RobotPlan rp;
  // The printed stack puts every link flat on the ground, servo beside servo;
  // a robot on legs is planned by plan_legged (leg_plan.h) instead.
  if (const Joint* j = first_hinge_with_height(p))
    throw_user_error(
        p.source_file, j->line, "joint '" + j->name + "'." + height_field(*j),
        "a hinge with a height (the anchor's third value) hangs a board on a leg: the link stack "
        "plans links side by side on the ground only (fabricate plans legs apart)");
  for (int j = 0; j < static_cast<int>(p.joints.size()); ++j)
    rp.joints.push_back(plan_joint(p, j, c));
  rp.links.resize(p.links.size());
  for (int i = 0; i < static_cast<int>(p.links.size()); ++i) {
    const Link& l = p.links[i];
    LinkPlan& lp = rp.links[i];
    lp.link = i;
    lp.z = stack_levels(p, i, c);
    lp.outline = placed_rectangle(-l.length / 2, l.length / 2, -l.width / 2, l.width / 2, 0.0, {});
    for (const JointPlan& jp : rp.joints) {
      const Joint& joint = p.joints[jp.joint];
      if (joint.parent == i) {
        lp.outline = clip_wedge(lp.outline, joint.parent_anchor, jp.parent_axis, jp.half_angle);
        lp.seats.push_back(make_seat(jp.joint, joint.parent_anchor, jp.parent_axis, c));
      }
      if (joint.child == i)
        lp.outline = clip_wedge(lp.outline, joint.child_anchor, jp.child_axis, jp.half_angle);
    }
    if (lp.outline.size() < 3)
      throw_user_error(p.source_file, l.line, "link '" + l.name + "'",
                       "nothing is left of it once its joints' wedges are cut; move its anchors "
                       "to its ends");
  }
  // The adapter rides on the horn face, over the child's top cover.
  for (const Joint& joint : p.joints) {
    const StackLevels& pz = rp.links[joint.parent].z;
    const StackLevels& cz = rp.links[joint.child].z;
    if (cz.top > pz.horn_top + 1e-9)
      throw_user_error(
          p.source_file, joint.line, "joint '" + joint.name + "'",
          fmt::format("link '{}' is {:.1f} mm high, above the {:.1f} mm horn face of the servo in "
                      "link '{}' that drives it: the horn adapter cannot reach over it; make the "
                      "links' heights closer",
                      p.links[joint.child].name, cz.top * 1e3, pz.horn_top * 1e3,
                      p.links[joint.parent].name));
  }
  // Two servos in one link must not overlap.
  for (const LinkPlan& lp : rp.links)
    for (size_t a = 0; a < lp.seats.size(); ++a)
      for (size_t b = a + 1; b < lp.seats.size(); ++b) {
        const std::vector<Vec2> both = intersect_convex(lp.seats[a].pocket, lp.seats[b].pocket);
        if (both.size() >= 3 && polygon_area(both) > 1e-9) {
          const Joint& ja = p.joints[lp.seats[a].joint];
          const Joint& jb = p.joints[lp.seats[b].joint];
          throw_user_error(
              p.source_file, jb.line, "joint '" + jb.name + "' parent_anchor",
              fmt::format(
                  "its servo would overlap joint '{}''s in link '{}': the anchors are {:.1f} "
                  "mm apart and an LX-16A case is {:.1f} mm wide (fabrication/lx16a.h)",
                  ja.name, p.links[lp.link].name, norm(ja.parent_anchor - jb.parent_anchor) * 1e3,
                  lx16a::kCaseWidth * 1e3));
        }
      }
  // Keep-outs, from the parent's seats in the region the child's wedge sweeps.
  for (JointPlan& jp : rp.joints) {
    const Joint& joint = p.joints[jp.joint];
    const double theta_c = std::atan2(jp.child_axis.y, jp.child_axis.x);
    const double start = theta_c + joint.lower - jp.half_angle;
    const double len = joint.upper - joint.lower + 2 * jp.half_angle;
    double r = 0.0;
    for (const ServoSeat& s : rp.links[joint.parent].seats)
      r = std::max(r, farthest_in_arc(s.tab, joint.parent_anchor, start, len));
    jp.keepout = r + c.joint_clearance;
    rp.links[joint.child].keepouts.push_back({jp.joint, joint.child_anchor, jp.keepout});
  }
  for (LinkPlan& lp : rp.links) {
    lp.screws = place_screws(p, lp, c);
    lp.cavity = body_cavity(lp, rp, c);
    lp.rings = ring_screws(lp, c);
  }
  for (LinkPlan& lp : rp.links) plan_cap(p, lp, c);
  return rp;
}

std::vector<std::vector<Vec2>> footprint_pieces(const LinkPlan& plan) {
  std::vector<std::vector<Vec2>> pieces = {plan.outline};
  for (const ServoSeat& s : plan.seats) pieces.push_back(s.tab);
  return pieces;
}

const ServoSeat* seat_for(const LinkPlan& plan, int joint) {
  for (const ServoSeat& s : plan.seats)
    if (s.joint == joint) return &s;
  return nullptr;
}

}  // namespace squama::fab
