// scene/robot_scene: the robot drawn as data, one box per link.
#include <catch2/catch.hpp>

#include "engine/model/rest_pose.h"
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
