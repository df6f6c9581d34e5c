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
      const std::vector<Vec2> outline = slot_outline(lay, s);
      REQUIRE(outline.size() == 6);
      for (size_t k = 0; k < outline.size(); ++k) {
        const Vec2 w = outline[k];
        CHECK(std::abs(w.x) <= 0.05 - c.edge_margin + 1e-12);
        CHECK(std::abs(w.y) <= 0.02 - c.edge_margin + 1e-12);
        // The mount centre is at least the keep-out radius from the outline's
        // boundary (sampled); a point inside a 10.4 mm slot is nearer than 5.2 mm.
        const Vec2 e = outline[(k + 1) % outline.size()] - w;
        for (int t = 0; t <= 100; ++t)
          CHECK(norm(lay.mounts[0].centre - (w + (t / 100.0) * e)) >= c.mount_keepout - 1e-12);
      }
      // The key chamfers sit on the slot's +x side: the outline's +x extreme is
      // narrower than its -x extreme.
      const Vec2 ax{std::cos(s.angle), std::sin(s.angle)};
      int front = 0, back = 0;
      for (Vec2 w : outline) {
        const double u = dot(w - s.centre, ax);
        front += std::abs(u - lay.slot_length / 2) < 1e-12;
        back += std::abs(u + lay.slot_length / 2) < 1e-12;
      }
      CHECK(front == 2);
      CHECK(back == 2);
      CHECK(norm(outline[2] - outline[3]) == Approx(lay.slot_width - 2 * lay.slot_chamfer));
    }
  }
}

TEST_CASE("chassis layout: a footprint too narrow for the key chamfers is a user error naming the scale") {
  ScaleType narrow = ten_mm_scale();
  narrow.source_file = "scales/narrow.toml";
  narrow.footprint_width_mm = 5;  // two 3 mm chamfers need more than 6 mm
  try {
    layout_chassis(one_link(0.1, 0.04), 0, 0.0, narrow, {});
    FAIL("expected a UserError");
  } catch (const UserError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("scales/narrow.toml: footprint_mm"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("key chamfers"));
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
