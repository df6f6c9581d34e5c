#include "fabrication/link_stack.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "engine/parsing/project_reader.h"
#include "fabrication/chassis_mesh.h"
#include "fabrication/keyed_outline.h"
#include "fabrication/lx16a.h"
#include "fabrication/mesh_primitives.h"
#include "fabrication/mesh_interference.h"
#include "fabrication/mesh_validity.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

namespace {

ScaleLibrary library() { return ScaleLibrary::load(test::source_dir() / "scales"); }

struct Layer {
  std::string name;
  TriMesh mesh;
  double top = 0.0;  // its top face, where the rings stand (z, link frame)
};

std::vector<Layer> stack(const Project& p, const RobotPlan& plan, int i, const ScaleLibrary& scales,
                         const ChassisParams& c) {
  const LinkPlan& lp = plan.links[i];
  const ChassisLayout lay = layout_chassis(p, lp, p.design.orientation[i], scales.at(p.links[i].scale), c);
  return {{"chassis", chassis_plate_mesh(lay, lp, c), lp.z.chassis_top},
          {"bottom_panel", bottom_panel_mesh(lay, lp, c), lp.z.bottom_top},
          {"body", body_mesh(lp, c), lp.z.body_top},
          {"upper_panel", upper_panel_mesh(lp, c), lp.z.upper_top},
          {"top_cover", top_cover_mesh(lp, c), lp.z.top}};
}

double top_of(const TriMesh& m) {
  double z = -1e9;
  for (const auto& v : m.vertices) z = std::max(z, v[2]);
  return z;
}

}  // namespace

TEST_CASE(
    "link stack: each layer's alignment rings seat in the counterbores above without touching, and a layer slid "
    "past the ring clearance hits them") {
  const ScaleLibrary scales = library();
  const Project p = read_project(test::project_path("five_link_fab.toml").string(), scales);
  const ChassisParams c;
  const RobotPlan plan = plan_robot(p, c);
  const double slide = c.ring_clearance + 0.05e-3;  // less than the screw holes' own play (0.2 mm)
  for (int i : {0, 4}) {  // head: 2 rings beside its servo; tail: 4
    const LinkPlan& lp = plan.links[i];
    INFO("link " << p.links[i].name);
    REQUIRE(lp.rings.size() >= 2);
    const std::vector<Layer> layers = stack(p, plan, i, scales, c);
    for (size_t k = 0; k + 1 < layers.size(); ++k) {
      const Layer& below = layers[k];
      const Layer& above = layers[k + 1];
      INFO(below.name << " under " << above.name);
      CHECK(check_solid(below.mesh).problems() == "");
      // The rings are part of the lower layer, standing ring_height proud.
      CHECK(top_of(below.mesh) == Approx(below.top + c.ring_height).margin(1e-9));
      for (Vec2 s : lp.rings) {
        LinkPlan one = lp;
        one.rings = {s};
        const TriMesh ring = alignment_rings(one, below.top, c);
        CHECK_FALSE(solids_interfere(ring, above.mesh));
        for (Point3 d : {Point3{slide, 0, 0}, Point3{0, -slide, 0}})
          CHECK(solids_interfere(ring, transformed(above.mesh, 0.0, d)));
      }
    }
    CHECK(top_of(layers.back().mesh) == Approx(lp.z.top).margin(1e-9));  // nothing stands on the cover
  }
}

TEST_CASE("link stack: every link of the shipped robots carries an alignment ring, clear of its servo pockets") {
  const ScaleLibrary scales = library();
  const ChassisParams c;
  for (const char* name : {"robot_s_nav.toml", "robot_y_nav.toml", "robot_i_nav.toml", "five_link_fab.toml"}) {
    const Project p = read_project(test::project_path(name).string(), scales);
    const RobotPlan plan = plan_robot(p, c);
    for (const LinkPlan& lp : plan.links) {
      INFO(name << " link " << p.links[lp.link].name);
      CHECK(!lp.rings.empty());
      if (lp.screws.size() >= 4) CHECK(lp.rings.size() >= 2);  // they locate the layers' rotation too
      for (Vec2 s : lp.rings) {
        CHECK(std::find_if(lp.screws.begin(), lp.screws.end(),
                           [&](Vec2 q) { return q.x == s.x && q.y == s.y; }) != lp.screws.end());
        for (const ServoSeat& seat : lp.seats)
          CHECK(distance_to_convex(seat.pocket, s) >= counterbore_radius(c) + c.ring_margin - 1e-12);
      }
    }
  }
}

TEST_CASE(
    "link stack: the servo cap holds each case down, clear of it and of the horn, under the horn adapter, lifted "
    "past its clearance the case hits the roof") {
  const ScaleLibrary scales = library();
  const ChassisParams c;
  // l2 of the S robot (one servo, case 1 mm above the top cover), the Y robot's
  // body (two servos side by side, one cap) and five_link_fab's neck (a 20 mm
  // link under a 41 mm case: a sleeve).
  for (const auto& [name, link] : {std::pair{"robot_s_nav.toml", "l2"}, std::pair{"robot_y_nav.toml", "body"},
                                   std::pair{"five_link_fab.toml", "neck"}}) {
    const Project p = read_project(test::project_path(name).string(), scales);
    const RobotPlan plan = plan_robot(p, c);
    const LinkPlan& lp = plan.links[p.link_index(link)];
    INFO(name << " link " << link);
    REQUIRE(lp.caps.size() == 1);
    const TriMesh cap = servo_cap_mesh(lp, 0, c);
    CHECK(check_solid(cap).problems() == "");
    CHECK(top_of(cap) <= lp.z.horn_top - c.cap_adapter_gap + 1e-9);
    CHECK(lp.cap_screws.size() >= 2);
    for (const ServoSeat& seat : lp.seats) {
      const TriMesh held = seated_servo_case(seat, lp.z);
      const double case_top = lp.z.servo_bottom + lx16a::kCaseHeight;
      const TriMesh horn = cylinder_mesh(seat.axis, lx16a::kHornDiameter / 2, case_top, lp.z.horn_top, 48);
      CHECK_FALSE(solids_interfere(held, cap));
      CHECK_FALSE(solids_interfere(horn, cap));
      CHECK(solids_interfere(transformed(held, 0.0, {0, 0, c.servo_clearance + 0.2e-3}), cap));
    }
    // The adapter of the joint this link hangs from, where it has one, rides
    // above the cap; its spacers stand on the cap where their screw clamps it
    // (the Y body's two), and would run through it from the top cover.
    for (size_t j = 0; j < p.joints.size(); ++j) {
      if (p.joints[j].child != lp.link) continue;
      CHECK_FALSE(solids_interfere(horn_adapter_mesh(p, plan, static_cast<int>(j), c), cap));
      const std::vector<Vec2> at = adapter_screws(p, plan, static_cast<int>(j));
      const std::vector<TriMesh> spacers = adapter_spacers(p, plan, static_cast<int>(j), c);
      REQUIRE(spacers.size() == at.size());
      for (size_t k = 0; k < at.size(); ++k) {
        bool on_cap = false;
        for (Vec2 q : lp.cap_screws) on_cap = on_cap || norm(q - at[k]) < 1e-9;
        const double bottom = bounding_box(spacers[k]).min[2];
        CHECK(bottom == Approx(on_cap ? lp.cap_top : lp.z.top).margin(1e-9));
        if (!on_cap) continue;
        const double horn_top = plan.links[p.joints[j].parent].z.horn_top;
        CHECK(solids_interfere(cylinder_mesh(at[k], c.boss_radius, lp.z.top, horn_top, 24), cap));
        CHECK_FALSE(solids_interfere(transformed(spacers[k], 0.0, {0, 0, 1e-5}), cap));
      }
    }
  }
}

TEST_CASE("link stack: a link seating servos at both ends gets a cap over each, clear of each other") {
  const ScaleLibrary scales = library();
  const ChassisParams c;
  Project p = read_project(test::project_path("robot_s_nav.toml").string(), scales);
  // head -> l2 turned round: l2 drives the head from its front end and l3 from its rear.
  Joint& neck = p.joints[0];
  std::swap(neck.parent, neck.child);
  std::swap(neck.parent_anchor, neck.child_anchor);
  const RobotPlan plan = plan_robot(p, c);
  const LinkPlan& lp = plan.links[p.link_index("l2")];
  REQUIRE(lp.seats.size() == 2);
  REQUIRE(lp.caps.size() == 2);
  const TriMesh front = servo_cap_mesh(lp, 0, c), rear = servo_cap_mesh(lp, 1, c);
  CHECK(check_solid(front).problems() == "");
  CHECK(check_solid(rear).problems() == "");
  CHECK_FALSE(solids_interfere(front, rear));
  for (const ServoSeat& seat : lp.seats)
    CHECK(solids_interfere(transformed(seated_servo_case(seat, lp.z), 0.0, {0, 0, c.servo_clearance + 0.2e-3}),
                           seat.joint == lp.seats[lp.caps[0].seats[0]].joint ? front : rear));
}

TEST_CASE("link stack: a servo that stays under the upper panel gets no cap: the top cover holds it") {
  const ScaleLibrary scales = library();
  const ChassisParams c;
  Project p = read_project(test::project_path("robot_s_nav.toml").string(), scales);
  for (Link& l : p.links) l.height = 0.05;  // servo lowered to keep its horn face at the top
  const RobotPlan plan = plan_robot(p, c);
  for (const LinkPlan& lp : plan.links) {
    INFO("link " << p.links[lp.link].name);
    CHECK(lp.caps.empty());
    // The case top stands below the cover's underside by at most a millimetre
    // (its horn face is level with the link's top).
    const double play = lp.z.upper_top - (lp.z.servo_bottom + lx16a::kCaseHeight);
    CHECK(play >= 0.0);
    CHECK(play <= 1e-3 + 1e-12);
    for (const ServoSeat& seat : lp.seats)
      CHECK(solids_interfere(transformed(seated_servo_case(seat, lp.z), 0.0, {0, 0, play + 0.2e-3}),
                             top_cover_mesh(lp, c)));
  }
}
