#include "fabrication/link_plan.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"
#include "fabrication/convex_polygon.h"
#include "fabrication/keyed_outline.h"
#include "fabrication/lx16a.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

namespace {

Project chain(double lower_deg, double upper_deg, double height = 0.04) {
  Project p;
  p.name = "chain";
  p.source_file = "chain.toml";
  for (const char* n : {"a", "b"}) {
    Link l;
    l.name = n;
    l.length = 0.1;
    l.width = 0.05;
    l.height = height;
    l.line = 3;
    p.links.push_back(l);
  }
  Joint j;
  j.name = "j";
  j.parent = 0;
  j.child = 1;
  j.parent_anchor = {-0.05, 0};
  j.child_anchor = {0.05, 0};
  j.lower = deg_to_rad(lower_deg);
  j.upper = deg_to_rad(upper_deg);
  j.line = 20;
  p.joints = {j};
  return p;
}

}  // namespace

TEST_CASE(
    "link plan: limits of +-120 deg leave 60 deg between the links, so each end is a 27 deg wedge "
    "(3 deg margin)") {
  const RobotPlan rp = plan_robot(chain(-120, 120), {});
  CHECK(rad_to_deg(rp.joints[0].half_angle) == Approx(27.0));
  CHECK(rp.joints[0].parent_axis.x == Approx(1.0));
  CHECK(rp.joints[0].child_axis.x == Approx(-1.0));
  // Narrower limits leave fuller ends.
  const RobotPlan narrow = plan_robot(chain(-60, 60), {});
  CHECK(rad_to_deg(narrow.joints[0].half_angle) == Approx(57.0));
  CHECK(polygon_area(narrow.links[1].outline) > polygon_area(rp.links[1].outline));
}

TEST_CASE(
    "link plan: the parent seats the servo on the anchor, the child keeps clear of the seat "
    "wherever its wedge can swing") {
  const ChassisParams c;
  const RobotPlan rp = plan_robot(chain(-120, 120), c);
  const LinkPlan& parent = rp.links[0];
  REQUIRE(parent.seats.size() == 1);
  const ServoSeat& seat = parent.seats[0];
  CHECK(seat.axis.x == Approx(-0.05));
  CHECK(inside_convex(seat.pocket, {-0.05 + lx16a::kCaseLength - lx16a::kAxisToNearEnd, 0}, 1e-9));
  REQUIRE(rp.links[1].keepouts.size() == 1);
  const double r = rp.joints[0].keepout;
  // Wherever the child's wedge can swing, its material (beyond r from the
  // axis) misses the parent's seat.
  const double beta = rp.joints[0].half_angle;
  for (double q = deg_to_rad(-120); q <= deg_to_rad(120) + 1e-9; q += deg_to_rad(2)) {
    for (double w = -beta; w <= beta + 1e-9; w += beta / 8) {
      const Vec2 dir = rotate(Vec2{-1, 0}, q + w);  // a direction inside the child's wedge
      for (double t = r; t < r + 0.05; t += 0.5e-3)
        CHECK_FALSE(inside_convex(seat.tab, seat.axis + t * dir, -1e-9));
    }
  }
  // ... and r is no larger than it must be: at r - 2 * joint_clearance some
  // reachable direction meets the seat.
  bool meets = false;
  for (double q = deg_to_rad(-120); q <= deg_to_rad(120) + 1e-9; q += deg_to_rad(0.5))
    for (double w : {-beta, beta})
      meets =
          meets ||
          inside_convex(seat.tab,
                        seat.axis + (r - 2 * c.joint_clearance) * rotate(Vec2{-1, 0}, q + w), 0.0);
  CHECK(meets);
  // The stack: chassis, bottom panel, body, upper panel, top cover; the
  // servo on the bottom panel, the horn above the top.
  CHECK(parent.z.chassis_top == Approx(c.plate_thickness));
  CHECK(parent.z.top == Approx(0.04));
  CHECK(parent.z.servo_bottom == Approx(parent.z.bottom_top));
  CHECK(parent.z.horn_top == Approx(parent.z.bottom_top + lx16a::kTotalHeight));
  CHECK(parent.screws.size() >= 2);
  CHECK(!parent.cavity.empty());
}

TEST_CASE(
    "link plan: limits that fold the links onto each other are a user error naming the joint's "
    "limits") {
  try {
    plan_robot(chain(-170, 170), {});
    FAIL("expected a UserError");
  } catch (const UserError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Contains("chain.toml:20"));
    CHECK_THAT(msg, Catch::Contains("joint 'j' limits_deg"));
    CHECK_THAT(msg, Catch::Contains("narrow the limits"));
  }
}

TEST_CASE("link plan: a link too low for the stack is a user error naming its height") {
  try {
    plan_robot(chain(-90, 90, 0.014), {});
    FAIL("expected a UserError");
  } catch (const UserError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("chain.toml:3: link 'a' height"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("too low for the printed stack"));
  }
}

TEST_CASE("link plan: a link height that leaves the servo cap's roof under 1 mm is a user error naming it") {
  // 43.7 mm: the case top at 41, the cover to 43.7, the horn face at 45 (an
  // adapter 0.5 mm above leaves a 0.8 mm roof). 43 mm leaves 1.5 mm.
  CHECK_NOTHROW(plan_robot(chain(-90, 90, 0.043), {}));
  try {
    plan_robot(chain(-90, 90, 0.0437), {});
    FAIL("expected a UserError");
  } catch (const UserError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("chain.toml:3: link 'a' height"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("servo cap's roof 0.8 mm"));
  }
}

TEST_CASE("link plan: two servos whose cases would overlap in one link are a user error") {
  Project p = chain(-90, 90);
  p.links.push_back(p.links[1]);
  p.links[2].name = "c";
  Joint j2 = p.joints[0];
  j2.name = "j2";
  j2.child = 2;
  j2.parent_anchor = {-0.05, 0.01};  // 10 mm from the first: the cases are 24.7 mm wide
  j2.line = 30;
  p.joints.push_back(j2);
  try {
    plan_robot(p, {});
    FAIL("expected a UserError");
  } catch (const UserError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("chain.toml:30: joint 'j2' parent_anchor"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("would overlap joint 'j'"));
  }
}

TEST_CASE("link plan: the Y robot's two legs get side-by-side servos at the body's rear") {
  const ScaleLibrary scales = ScaleLibrary::load(test::source_dir() / "scales");
  const Project p = read_project(test::project_path("robot_y_nav.toml").string(), scales);
  const RobotPlan rp = plan_robot(p, {});
  int body = -1;
  for (size_t i = 0; i < p.links.size(); ++i)
    if (p.links[i].name == "body") body = static_cast<int>(i);
  REQUIRE(body >= 0);
  REQUIRE(rp.links[body].seats.size() == 2);
  for (const ServoSeat& s : rp.links[body].seats) CHECK(std::cos(s.heading) == Approx(1.0));
}

TEST_CASE("link plan: a child taller than its servo's horn face is a user error naming the joint") {
  Project p = chain(-90, 90, 0.02);
  p.links[1].height = 0.05;  // the horn face of a servo on a 20 mm link is at 6 + 39 = 45 mm
  try {
    plan_robot(p, {});
    FAIL("expected a UserError");
  } catch (const UserError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("chain.toml:20: joint 'j'"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("the horn adapter cannot reach over it"));
  }
  p.links[1].height = 0.045;  // level with the horn face: buildable, no spacers
  CHECK_NOTHROW(plan_robot(p, {}));
}
