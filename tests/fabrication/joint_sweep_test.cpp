#include "fabrication/joint_sweep.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "fabrication/convex_polygon.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

namespace {

ScaleLibrary library() {
  return ScaleLibrary::load(test::source_dir() / "scales");
}

std::string describe(const std::vector<Interference>& found) {
  std::string s;
  for (size_t i = 0; i < found.size() && i < 5; ++i)
    s += "joint " + std::to_string(found[i].joint) + " at " +
         std::to_string(rad_to_deg(found[i].angle)) + " deg: " + found[i].parent_part + " x " +
         found[i].child_part + "\n";
  return s;
}

}  // namespace

TEST_CASE("joint sweep: the sweep visits both limits in steps no larger than asked") {
  Joint j;
  j.lower = deg_to_rad(-120);
  j.upper = deg_to_rad(120);
  const std::vector<double> a = sweep_angles(j, deg_to_rad(10));
  CHECK(a.size() == 25);
  CHECK(a.front() == Approx(j.lower));
  CHECK(a.back() == Approx(j.upper));
}

TEST_CASE(
    "joint sweep: every joint of the S, Y and five-link robots turns through its limits with no "
    "printed part touching another link's or a servo") {
  const ScaleLibrary scales = library();
  for (const char* name : {"robot_s_nav.toml", "robot_y_nav.toml", "five_link_fab.toml"}) {
    INFO(name);
    const Project p = read_project(test::project_path(name).string(), scales);
    const FabricationResult r = fabricate(p, scales, p.design.orientation, {});
    const std::vector<Interference> found = sweep_joints(p, r, deg_to_rad(10));
    INFO(describe(found));
    CHECK(found.empty());
  }
}

TEST_CASE("joint sweep: it finds the collisions of links cut too wide or too close to the servo") {
  const ScaleLibrary scales = library();
  const Project p = read_project(test::project_path("five_link_fab.toml").string(), scales);
  // Wedges 15 deg wider per side than the limits allow: the links meet near the limits.
  ChassisParams wide;
  wide.wedge_margin = deg_to_rad(-15);
  const std::vector<Interference> a =
      sweep_joints(p, fabricate(p, scales, p.design.orientation, wide), deg_to_rad(10));
  CHECK(!a.empty());
  bool at_limit = false;
  for (const Interference& i : a)
    at_limit = at_limit || std::abs(std::abs(i.angle) - deg_to_rad(120)) < 1e-9;
  CHECK(at_limit);
  // A child end cut 8 mm short of the servo seat's reach hits the seat.
  ChassisParams close;
  close.joint_clearance = -8e-3;
  const std::vector<Interference> b =
      sweep_joints(p, fabricate(p, scales, p.design.orientation, close), deg_to_rad(10));
  CHECK(!b.empty());
}

namespace {

// Whether the simulated boxes of two sibling links, each grown by `margin`
// on every side, overlap at the joints' angles (in the parent's frame).
bool boxes_meet(const Project& p, int ja, double qa, int jb, double qb, double margin) {
  auto box = [&](int j, double q) {
    const Joint& jt = p.joints[j];
    const Link& l = p.links[jt.child];
    const Vec2 off = jt.parent_anchor - rotate(jt.child_anchor, q);
    return placed_rectangle(-0.5 * l.length - margin, 0.5 * l.length + margin, -0.5 * l.width - margin,
                            0.5 * l.width + margin, q, off);
  };
  return std::abs(polygon_area(intersect_convex(box(ja, qa), box(jb, qb)))) > 1e-10;
}

}  // namespace

TEST_CASE("joint sweep: the Y robot's printed legs touch each other only where its simulated links come within 5 mm") {
  // The legs hang 30 mm apart from the body's tail: over +-120 deg each they
  // meet, in print as in the simulation's self-collision. What the user relies
  // on: the simulated boxes stand for the printed parts, which reach past a
  // box only by the servo seat and adapter, under 5 mm.
  const ScaleLibrary scales = library();
  const Project p = read_project(test::project_path("robot_y_nav.toml").string(), scales);
  const FabricationResult r = fabricate(p, scales, p.design.orientation, {});
  const std::vector<Interference> found = sweep_siblings(p, r, deg_to_rad(20));
  REQUIRE(!found.empty());  // they do meet: the check is not vacuous
  int beyond_5mm = 0, beyond_box = 0;
  for (const Interference& i : found) {
    CHECK(p.joints[i.joint].parent == p.joints[i.other_joint].parent);
    beyond_5mm += boxes_meet(p, i.joint, i.angle, i.other_joint, i.other_angle, 5e-3) ? 0 : 1;
    beyond_box += boxes_meet(p, i.joint, i.angle, i.other_joint, i.other_angle, 0.0) ? 0 : 1;
  }
  CHECK(beyond_5mm == 0);
  CHECK(beyond_box > 0);  // the seats do reach past the bare boxes near the range ends
  // At the rest angles (-35 / +35 deg) the legs are clear.
  Project rest = p;
  for (Joint& j : rest.joints)
    if (j.parent == p.link_index("body")) j.lower = j.upper = j.rest_angle;
  CHECK(sweep_siblings(rest, r, deg_to_rad(20)).empty());
}
