#include "fabrication/chassis_layout.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "engine/util/angles.h"
#include "engine/util/user_error.h"

using namespace squama;
using namespace squama::fab;

namespace {

ScaleType ten_mm_scale() {
  ScaleType s;
  s.id = "ten";
  s.footprint_length_mm = 10;
  s.footprint_width_mm = 10;
  return s;
}

Project one_link(double length, double width) {
  Project p;
  p.name = "one";
  p.source_file = "one.toml";
  Link l;
  l.name = "solo";
  l.length = length;
  l.width = width;
  l.line = 7;
  p.links = {l};
  p.design.orientation = {0.0};
  return p;
}

Project two_links(double length, double width) {
  Project p = one_link(length, width);
  p.links.push_back(p.links[0]);
  p.links[1].name = "second";
  Joint j;
  j.name = "hinge";
  j.parent = 0;
  j.child = 1;
  j.parent_anchor = {-length / 2, 0};
  j.child_anchor = {length / 2, 0};
  p.joints = {j};
  return p;
}

}  // namespace

TEST_CASE("chassis layout: a 100 x 40 mm plate at 0 deg holds a 7 x 3 grid of 10.4 mm slots") {
  // 10 mm footprint + 2 x 0.2 mm clearance on a 12.4 mm pitch, 2 mm margin:
  // 7 slots span 84.8 mm <= 96 mm along x, 3 span 35.2 mm <= 36 mm along y.
  const ChassisLayout lay = layout_chassis(one_link(0.1, 0.04), 0, 0.0, ten_mm_scale(), {});
  CHECK(lay.slots.size() == 21);
  CHECK(lay.slot_length == Approx(10.4e-3));
  CHECK(lay.dropped_mount == 0);
}

TEST_CASE("chassis layout: every kept slot lies inside the plate margin and clear of the mounts") {
  const ChassisParams c;
  const Project p = two_links(0.1, 0.04);
  for (double deg : {0.0, 17.0, 45.0, 90.0, 133.0, 250.0}) {
    const ChassisLayout lay = layout_chassis(p, 0, deg_to_rad(deg), ten_mm_scale(), c);
    REQUIRE(lay.mounts.size() == 1);
    REQUIRE(!lay.slots.empty());
    CHECK(lay.grid_slots >= static_cast<int>(lay.slots.size()) + lay.dropped_edge + lay.dropped_mount);
    for (const Slot& s : lay.slots) {
      CHECK(std::abs(s.angle - deg_to_rad(deg)) < 1e-12);
      for (Vec2 k : {Vec2{1, 1}, Vec2{-1, 1}, Vec2{-1, -1}, Vec2{1, -1}}) {
        const Vec2 w = s.centre + rotate(Vec2{k.x * lay.slot_length / 2, k.y * lay.slot_width / 2}, s.angle);
        CHECK(std::abs(w.x) <= 0.05 - c.edge_margin + 1e-12);
        CHECK(std::abs(w.y) <= 0.02 - c.edge_margin + 1e-12);
      }
      // The mount centre is outside the slot grown by the keep-out radius.
      const Vec2 q = rotate(lay.mounts[0].centre - s.centre, -s.angle);
      const double dx = std::max(std::abs(q.x) - lay.slot_length / 2, 0.0);
      const double dy = std::max(std::abs(q.y) - lay.slot_width / 2, 0.0);
      CHECK(std::hypot(dx, dy) >= c.mount_keepout - 1e-12);
    }
  }
}

TEST_CASE("chassis layout: a mount at a link end is moved inside the plate") {
  const ChassisParams c;
  const ChassisLayout lay = layout_chassis(two_links(0.1, 0.04), 0, 0.0, ten_mm_scale(), c);
  CHECK(lay.mounts[0].anchor.x == Approx(-0.05));
  CHECK(lay.mounts[0].centre.x == Approx(-0.05 + c.mount_inset));
  CHECK(lay.dropped_mount > 0);
}

TEST_CASE("chassis layout: a link too small for one slot is a user error naming file:line and link") {
  try {
    layout_chassis(two_links(0.03, 0.014), 0, 0.0, ten_mm_scale(), {});
    FAIL("expected a UserError");
  } catch (const UserError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Contains("one.toml:7"));
    CHECK_THAT(msg, Catch::Contains("link 'solo'"));
    CHECK_THAT(msg, Catch::Contains("no scale slot fits"));
  }
}
