// scene/topology_scene: the robot's tree drawn as nodes and edges.
#include <catch2/catch.hpp>

#include <cmath>
#include "engine/parsing/project_reader.h"
#include "engine/io/trajectory.h"
#include "engine/model/rest_pose.h"
#include "engine/scene/curves_scene.h"
#include "engine/scene/friction_chart.h"
#include "engine/scene/palette.h"
#include "engine/scene/robot_scene.h"
#include "engine/scene/ticks.h"
#include "engine/scene/topology_scene.h"
#include "engine/scene/view.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::scene;

namespace {

Project three_link() {
  return read_project(test::project_path("three_link_square_rearward.toml").string(), test::shipped_scales());
}

}  // namespace

TEST_CASE("topology_scene: a chain is laid out along +x from its root, one node per link") {
  Project p = three_link();
  auto at = topology_layout(p);
  CHECK(at[0].x < at[1].x);
  CHECK(at[1].x < at[2].x);
  CHECK(at[0].y == at[2].y);
  Scene s = topology_scene(p);
  CHECK(s.circles.size() == 3);
  CHECK(s.polylines.size() == 2);
}
