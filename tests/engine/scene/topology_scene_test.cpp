// scene/topology_scene: the robot's tree drawn as nodes and edges.
#include <catch2/catch.hpp>

#include "engine/scene/topology_scene.h"
#include "scale_library_fixture.h"

using namespace squama;
using namespace squama::scene;

TEST_CASE("topology_scene: a chain is laid out along +x from its root, one node per link") {
  Project p = test::shipped_project("three_link_square_rearward.toml");
  auto at = topology_layout(p);
  CHECK(at[0].x < at[1].x);
  CHECK(at[1].x < at[2].x);
  CHECK(at[0].y == at[2].y);
  Scene s = topology_scene(p);
  CHECK(s.circles.size() == 3);
  CHECK(s.polylines.size() == 2);
}
