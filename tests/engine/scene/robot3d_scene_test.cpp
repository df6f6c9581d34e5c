// The simulation view's 3D mode (contact mode): each link is a box at its
// rigid transform, its top face drawn where the camera projects it, a lifted
// link rises in the picture while its shadow stays on the ground, and the
// camera follows the robot at a constant scale.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/parsing/project_reader.h"
#include "engine/model/rest_pose.h"
#include "engine/scene/palette.h"
#include "engine/scene/robot3d_scene.h"
#include "scale_library_fixture.h"

using namespace squama;
using namespace squama::scene;

namespace {

const Project& contact_project() {
  static const Project p = test::shipped_project("three_link_square_contact.toml");
  return p;
}

bool inside(const Triangle& t, Vec2 p) {
  const double d1 = cross(t.b - t.a, p - t.a), d2 = cross(t.c - t.b, p - t.b), d3 = cross(t.a - t.c, p - t.c);
  return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

// The colour of the last-drawn (nearest) facet covering p, or alpha 0.
Color facet_at(const Scene& s, Vec2 p) {
  Color c{0, 0, 0, 0};
  for (const Triangle& t : s.triangles)
    if (inside(t, p)) c = t.fill;
  return c;
}

bool is_link_shade(Color c) {
  // shaded(link_fill, lambert) scales every channel by the same factor in [0.35, 1].
  const double k = c.b / double(palette::link_fill.b);
  return c.a == 255 && k >= 0.34 && k <= 1.0 && std::abs(c.r - k * palette::link_fill.r) <= 1.5 &&
         std::abs(c.g - k * palette::link_fill.g) <= 1.5;
}

}  // namespace

TEST_CASE("robot 3d scene: every link's top face is drawn where the camera projects its centre") {
  const Project& p = contact_project();
  const std::vector<LinkPose3> bodies = upright_bodies(p, rest_poses(p));
  const Scene s = robot3d_scene(p, bodies, {});
  CHECK(s.triangles.size() >= 3 * bodies.size());  // at least three visible faces per box
  CHECK(s.triangles.size() <= 6 * bodies.size());  // back faces culled
  const OrbitProjection cam = robot3d_camera(p, bodies, {});
  for (size_t i = 0; i < bodies.size(); ++i) {
    Vec2 q;
    REQUIRE(cam.project(bodies[i].to_world({0, 0, 0.5 * p.links[i].height}), q));
    INFO("link " << i);
    CHECK(is_link_shade(facet_at(s, q)));
    CHECK(q.x >= s.extent.min.x);
    CHECK(q.x <= s.extent.max.x);
    CHECK(q.y >= s.extent.min.y);
    CHECK(q.y <= s.extent.max.y);
  }
}

TEST_CASE("robot 3d scene: a lifted link rises in the picture while its shadow stays on the ground") {
  const Project& p = contact_project();
  std::vector<LinkPose3> bodies = upright_bodies(p, rest_poses(p));
  const OrbitProjection cam = robot3d_camera(p, bodies, {});
  const Scene before = robot3d_scene(p, bodies, {});
  bodies[1].p[2] += 0.05;
  const Scene after = robot3d_scene(p, bodies, {});
  Vec2 low, high;
  REQUIRE(cam.project({bodies[1].p[0], bodies[1].p[1], bodies[1].p[2] - 0.05}, low));
  REQUIRE(cam.project({bodies[1].p[0], bodies[1].p[1], bodies[1].p[2]}, high));
  CHECK(high.y > low.y + 0.05);  // the camera looks down: up in the world is up in the picture
  CHECK(is_link_shade(facet_at(after, high)));
  // Shadows are the filled polylines; the middle link's did not move.
  std::vector<const Polyline*> shadows_before, shadows_after;
  for (const Polyline& l : before.polylines)
    if (l.fill.a > 0) shadows_before.push_back(&l);
  for (const Polyline& l : after.polylines)
    if (l.fill.a > 0) shadows_after.push_back(&l);
  REQUIRE(shadows_before.size() == p.links.size());
  REQUIRE(shadows_after.size() == p.links.size());
  for (size_t k = 0; k < 4; ++k) {
    CHECK(shadows_after[1]->points[k].x == Approx(shadows_before[1]->points[k].x).margin(1e-12));
    CHECK(shadows_after[1]->points[k].y == Approx(shadows_before[1]->points[k].y).margin(1e-12));
  }
}

TEST_CASE("robot 3d scene: the camera follows the robot at a constant scale") {
  const Project& p = contact_project();
  std::vector<LinkPose3> bodies = upright_bodies(p, rest_poses(p));
  const Scene here = robot3d_scene(p, bodies, {});
  for (LinkPose3& b : bodies) b.p[0] += 3.0, b.p[1] -= 2.0;
  const Scene there = robot3d_scene(p, bodies, {});
  CHECK(there.extent.min.x == here.extent.min.x);
  CHECK(there.extent.max.y == here.extent.max.y);
  REQUIRE(there.triangles.size() == here.triangles.size());
  for (size_t t = 0; t < here.triangles.size(); ++t) {
    CHECK(there.triangles[t].a.x == Approx(here.triangles[t].a.x).margin(1e-9));
    CHECK(there.triangles[t].a.y == Approx(here.triangles[t].a.y).margin(1e-9));
  }
}

TEST_CASE("robot 3d scene: a tilted link's box follows its rotation") {
  // Roll the head link 90 degrees about its x axis: its width now stands
  // vertically, so the top of the box is at half the width, not half the height.
  const Project& p = contact_project();
  std::vector<LinkPose3> bodies = upright_bodies(p, rest_poses(p));
  const LinkPose3 upright = bodies[0];
  MeshPart flat = link_box(p.links[0], upright, palette::link_fill);
  LinkPose3 rolled = upright;
  const double heading = std::atan2(upright.R[3], upright.R[0]);
  const double c = std::cos(heading), s = std::sin(heading);
  rolled.R = {c, 0, s, s, 0, -c, 0, 1, 0};  // x axis kept, y axis to +z
  MeshPart tilted = link_box(p.links[0], rolled, palette::link_fill);
  double top_flat = -1e9, top_tilted = -1e9;
  for (const auto& v : flat.vertices) top_flat = std::max(top_flat, v[2]);
  for (const auto& v : tilted.vertices) top_tilted = std::max(top_tilted, v[2]);
  CHECK(top_flat == Approx(upright.p[2] + 0.5 * p.links[0].height));
  CHECK(top_tilted == Approx(upright.p[2] + 0.5 * p.links[0].width));
}

TEST_CASE("robot 3d scene: on terrain the boards stand on the shaded snow and the camera follows the robot down the slope") {
  Project p = test::shipped_project("ski.toml");
  p.terrain.relief = Relief::none;  // the plain 20 deg slope
  std::vector<LinkPose3> bodies = upright_bodies(p, rest_poses(p));
  for (size_t i = 1; i < bodies.size(); ++i) {  // the boards' bottom centres on the surface
    const Point3 foot = bodies[i].to_world({0, 0, -0.5 * p.links[i].height});
    CHECK(foot[2] == Approx(sample_terrain(p.terrain, foot[0], foot[1]).height).margin(1e-9));
  }
  const Scene here = robot3d_scene(p, bodies, {});
  auto is_snow = [](Color c) {  // shaded(terrain, lambert): every channel scaled alike
    const double k = c.b / double(palette::terrain.b);
    return c.a == 255 && std::abs(c.r - k * palette::terrain.r) <= 1.5 && std::abs(c.g - k * palette::terrain.g) <= 1.5;
  };
  // The snow: filled polylines drawn first (under the grid and the shadows),
  // a 40 x 40 height field in view; the boxes' facets come after all polylines.
  size_t snow = 0;
  while (snow < here.polylines.size() && is_snow(here.polylines[snow].fill)) ++snow;
  CHECK(snow > 1000);
  CHECK(snow < here.polylines.size());  // grid lines and shadows over it
  size_t links = 0;
  for (const Triangle& t : here.triangles) links += is_link_shade(t.fill) ? 1 : 0;
  CHECK(links >= 3 * bodies.size());
  // 3 m further down the slope the picture is the same: the camera follows.
  const double drop = 3.0 * std::tan(p.terrain.slope);
  for (LinkPose3& b : bodies) b.p[0] += 3.0, b.p[2] -= drop;
  const OrbitProjection cam_here = robot3d_camera(p, upright_bodies(p, rest_poses(p)), {});
  const OrbitProjection cam_there = robot3d_camera(p, bodies, {});
  Vec2 a, b;
  REQUIRE(cam_here.project(upright_bodies(p, rest_poses(p))[0].p, a));
  REQUIRE(cam_there.project(bodies[0].p, b));
  CHECK(b.x == Approx(a.x).margin(1e-9));
  CHECK(b.y == Approx(a.y).margin(1e-9));
}
