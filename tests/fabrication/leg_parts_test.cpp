// The ski robot's printed legs and boards (fabrication/leg_plan.h): the
// servo held upside down in its cradle, the boards turning under it, the
// legs screwed to the body's floor.
#include "fabrication/leg_parts.h"

#include <catch2/catch.hpp>

#include <string>

#include "engine/parsing/project_reader.h"
#include "fabrication/chassis_mesh.h"
#include "fabrication/mesh_interference.h"
#include "fabrication/mesh_primitives.h"
#include "fabrication/mesh_validity.h"
#include "fabrication/part_files.h"
#include "fabrication/ski_robot.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

namespace {

using test_ski::Ski;

const Ski& ski() {
  static const Ski s;
  return s;
}

bool solid(const TriMesh& m) {
  const SolidCheck c = check_solid(to_file_millimetres(m));
  INFO(c.problems());
  return c.ok();
}

}  // namespace

TEST_CASE(
    "legs: the servo stands upside down in its cradle, clear of it, held between its roof and the "
    "retainer") {
  const Ski& s = ski();
  REQUIRE(s.plan.legs.size() == 2);
  const double cl = s.params.servo_clearance;
  for (const LegPlan& leg : s.plan.legs) {
    INFO("joint " << s.project.joints[leg.joint].name);
    const TriMesh cradle = leg_mesh(s.body(), leg, s.params),
                  retainer = retainer_mesh(leg, s.params);
    CHECK(solid(cradle));
    CHECK(solid(retainer));
    // Hanging, the case rests on the retainer; it has `cl` of play up to the roof.
    const TriMesh held = legged_servo_case(leg), horn = legged_horn(leg);
    const TriMesh floating = transformed(held, 0.0, {0, 0, 0.5 * cl});
    CHECK_FALSE(solids_interfere(floating, cradle));
    CHECK_FALSE(solids_interfere(floating, retainer));
    CHECK(solids_interfere(transformed(held, 0.0, {0, 0, cl + 0.2e-3}), cradle));
    CHECK(solids_interfere(transformed(held, 0.0, {0, 0, -0.2e-3}), retainer));
    // The horn (its envelope, up to the case) turns inside the retainer's hole, under the cradle.
    const TriMesh turning = transformed(horn, 0.0, {0, 0, -0.1e-3});
    CHECK_FALSE(solids_interfere(turning, cradle));
    CHECK_FALSE(solids_interfere(turning, retainer));
    // The horn's axis is the hinge.
    const Box3 hb = bounding_box(horn);
    CHECK(0.5 * (hb.min[0] + hb.max[0]) == Approx(leg.axis.x).margin(1e-6));
    CHECK(0.5 * (hb.min[1] + hb.max[1]) == Approx(leg.axis.y).margin(1e-6));
  }
}

TEST_CASE("legs: each board turns through its joint's limits under its leg without touching it") {
  const Ski& s = ski();
  for (const BoardPlan& b : s.plan.boards) {
    const Joint& j = s.project.joints[b.joint];
    const LegPlan& leg = s.plan.legs[b.joint];
    const Link& link = s.project.links[b.link];
    const ChassisLayout lay = layout_chassis(
        s.project, b.plan, s.project.design.orientation[b.link], s.scales.at(link.scale), s.params);
    // As fabricate writes them: without the micrometre slivers the cuts leave (part_files.h).
    const TriMesh chassis = tidy(chassis_plate_mesh(lay, b.plan, s.params)),
                  cover = tidy(board_cover_mesh(lay, b, s.params));
    CHECK(solid(cover));
    // The horn's face is the cover's top, on the hinge.
    CHECK(bounding_box(cover).max[2] + b.bottom_z == Approx(leg.horn_face).margin(1e-9));
    const TriMesh cradle = leg_mesh(s.body(), leg, s.params),
                  retainer = retainer_mesh(leg, s.params), held = legged_servo_case(leg);
    for (double a : {j.lower, 0.5 * j.lower, 0.0, 0.5 * j.upper, j.upper}) {
      INFO("board " << link.name << " at " << a << " rad");
      const Vec2 origin = j.parent_anchor - rotate(b.axis, a);
      for (const TriMesh* part : {&chassis, &cover}) {
        const TriMesh placed = transformed(*part, a, {origin.x, origin.y, b.bottom_z});
        CHECK_FALSE(solids_interfere(placed, cradle));
        CHECK_FALSE(solids_interfere(placed, retainer));
        CHECK_FALSE(solids_interfere(placed, held));
      }
    }
  }
}

TEST_CASE(
    "legs: the flange screws pass the body's floor and bite into the flange, and the legs stand "
    "clear of the tray") {
  const Ski& s = ski();
  const TriMesh tray = body_tray_mesh(s.body(), s.plan, s.params);
  CHECK(solid(tray));
  CHECK(solid(body_lid_mesh(s.body(), s.plan, s.params)));
  const double bottom = -0.5 * s.body().height;
  for (const LegPlan& leg : s.plan.legs) {
    const TriMesh cradle = leg_mesh(s.body(), leg, s.params);
    CHECK_FALSE(solids_interfere(transformed(cradle, 0.0, {0, 0, -1e-5}), tray));
    for (Vec2 screw : leg.flange_screws) {
      // An M2 shank (1.9 mm) from inside the tray down 6 mm.
      const TriMesh shank = cylinder_mesh(screw, 0.95e-3, bottom + s.plan.body.floor - 6e-3 + 1e-4,
                                          bottom + s.plan.body.floor + 1e-4, 16);
      CHECK_FALSE(solids_interfere(shank, tray));
      CHECK(solids_interfere(shank, cradle));
    }
  }
}
