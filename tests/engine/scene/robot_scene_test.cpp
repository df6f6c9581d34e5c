// scene/robot_scene: the robot drawn as data, one box per link.
#include <catch2/catch.hpp>

#include "engine/model/rest_pose.h"
#include "engine/scene/palette.h"
#include "engine/scene/robot_scene.h"
#include "scale_library_fixture.h"

using namespace squama;
using namespace squama::scene;

TEST_CASE("robot_scene: one box per link at its pose, with the link's size") {
  Project p = test::shipped_project("three_link_square_rearward.toml");
  Scene s = scene_from_poses(p, rest_poses(p));
  REQUIRE(s.boxes.size() == 3);
  CHECK(s.boxes[1].center.x == Approx(-0.1));
  CHECK(s.boxes[1].half_extent.x == Approx(0.05));
  CHECK(s.circles.size() == 2);  // joints
  Extent e = s.extent;
  CHECK(e.min.x < -0.25);
  CHECK(e.max.x > 0.05);
}

TEST_CASE("robot_scene: obstacles, grid walls and objects are drawn, objects at the poses given") {
  Project p = test::shipped_project("three_link_push.toml");
  Obstacle seg;
  seg.shape = ObstacleShape::segment;
  seg.from = {1.0, -1.0};
  seg.to = {1.0, 1.0};
  p.world.obstacles.push_back(seg);
  p.world.grid.cell = 0.1;
  p.world.grid.origin = {-2.0, -2.0};
  p.world.grid.rows = {"#.##"};
  const size_t plain = scene::scene_from_poses(test::shipped_project("three_link_square_rearward.toml"),
                                               rest_poses(p))
                           .boxes.size();
  scene::RobotOverlay overlay;
  overlay.objects = {{0.7, 0.3, 0.5}};
  const scene::Scene s = scene::scene_from_poses(p, rest_poses(p), overlay);
  REQUIRE(s.boxes.size() == plain + 3);  // two wall runs and the cube
  bool cube = false;
  for (const scene::Box& b : s.boxes)
    cube = cube || (b.fill == scene::palette::object_fill && b.center.x == Approx(0.7) && b.theta == Approx(0.5));
  CHECK(cube);
  bool wall = false;
  for (const scene::Polyline& l : s.polylines)
    wall = wall || (l.points.size() == 2 && l.points[0].x == Approx(1.0) && l.points[1].y == Approx(1.0));
  CHECK(wall);
}
