// model/topology: the link/joint graph. Trees are ordered parents first,
// separate bodies are separate roots, and impossible graphs are user errors
// naming the file.
#include <catch2/catch.hpp>

#include "engine/model/chain_robot.h"
#include "engine/model/topology.h"
#include "engine/util/user_error.h"

using namespace squama;

namespace {

// A Y: link0 - link1, link1 -> link2 and link1 -> link3.
Project y_robot() {
  ChainSpec spec;
  spec.links = 3;
  Project p = make_chain_robot(spec);
  p.task.gait.clear();
  p.links.push_back(p.links[2]);
  p.links[3].name = "leg";
  Joint j = p.joints[1];
  j.name = "hip";
  j.child = 3;
  p.joints.push_back(j);
  return p;
}

}  // namespace

TEST_CASE("topology: a Y-shaped tree is one body, parents before children, with 3 + joints planar dofs") {
  const Project p = y_robot();
  const Topology t = build_topology(p);
  CHECK(t.body_count() == 1);
  CHECK(t.roots == std::vector<int>{0});
  CHECK(t.parent_joint[0] == -1);
  CHECK(t.child_joints[1].size() == 2);  // the fork
  std::vector<int> position(4);
  for (size_t i = 0; i < t.order.size(); ++i) position[static_cast<size_t>(t.order[i])] = static_cast<int>(i);
  for (const Joint& j : p.joints) CHECK(position[static_cast<size_t>(j.parent)] < position[static_cast<size_t>(j.child)]);
  CHECK(planar_dofs(t, p) == 3 + 3);
}

TEST_CASE("topology: links without joints are separate bodies, each its own root") {
  ChainSpec spec;
  spec.links = 3;
  Project p = make_chain_robot(spec);
  p.joints.clear();
  p.task.gait.clear();
  const Topology t = build_topology(p);
  CHECK(t.body_count() == 3);
  CHECK(t.body_of_link == std::vector<int>{0, 1, 2});
  CHECK(planar_dofs(t, p) == 9);
}

TEST_CASE("topology: a second parent and a cycle are user errors naming the file") {
  Project two = y_robot();
  two.joints[2].child = 2;  // link2 would have two parents
  CHECK_THROWS_WITH(build_topology(two), Catch::Contains(two.source_file));
  Project cycle = y_robot();
  cycle.joints[2].parent = 2;
  cycle.joints[2].child = 0;  // link0 -> link1 -> link2 -> link0
  CHECK_THROWS_WITH(build_topology(cycle), Catch::Contains(cycle.source_file));
  Project rerooted = y_robot();
  rerooted.joints[2].parent = 3;
  rerooted.joints[2].child = 0;  // leg -> link0 -> link1 -> link2: a tree rooted at the leg
  CHECK(build_topology(rerooted).roots == std::vector<int>{3});
}
