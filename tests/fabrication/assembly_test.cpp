#include "fabrication/assembly.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/parsing/project_reader.h"
#include "fabrication/fabricate.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

namespace {

ScaleLibrary library() {
  return ScaleLibrary::load(test::source_dir() / "scales");
}

Vec2 world(const Pose2& pose, Vec2 local) {
  return pose.position + rotate(local, pose.heading);
}

}  // namespace

TEST_CASE("assembly: at the rest pose every joint's two anchors meet, turned by its rest angle") {
  const ScaleLibrary scales = library();
  for (const char* name : {"robot_s_nav.toml", "robot_y_nav.toml", "five_link_fab.toml"}) {
    INFO(name);
    const Project p = read_project(test::project_path(name).string(), scales);
    const std::vector<Pose2> pose = rest_link_poses(p);
    REQUIRE(pose.size() == p.links.size());
    for (const Joint& j : p.joints) {
      INFO("joint " << j.name);
      const Vec2 a = world(pose[j.parent], j.parent_anchor);
      const Vec2 b = world(pose[j.child], j.child_anchor);
      CHECK(a.x == Approx(b.x).margin(1e-12));
      CHECK(a.y == Approx(b.y).margin(1e-12));
      CHECK(pose[j.child].heading - pose[j.parent].heading == Approx(j.rest_angle).margin(1e-12));
    }
  }
}

TEST_CASE(
    "assembly: five_link_fab holds each chassis, every scale in its slot and one servo per joint") {
  const ScaleLibrary scales = library();
  const Project p = read_project(test::project_path("five_link_fab.toml").string(), scales);
  const FabricationResult r = fabricate(p, scales, p.design.orientation, {});
  size_t slots = 0;
  for (const ChassisLayout& lay : r.layouts) slots += lay.slots.size();
  REQUIRE(r.assembly.size() == p.links.size() + slots + p.joints.size());
  std::map<std::string, int> by_kind;
  for (const NamedMesh& m : r.assembly) {
    if (m.name.size() > 8 && m.name.substr(m.name.size() - 8) == "_chassis")
      ++by_kind["chassis"];
    else if (m.name.find("_scale_") != std::string::npos)
      ++by_kind["scale"];
    else if (m.name.rfind("servo_", 0) == 0)
      ++by_kind["servo"];
  }
  CHECK(by_kind["chassis"] == static_cast<int>(p.links.size()));
  CHECK(by_kind["scale"] == static_cast<int>(slots));
  CHECK(by_kind["servo"] == static_cast<int>(p.joints.size()));

  // The chassis sit at their rest poses (mm), and each servo stands on its parent's plate.
  const std::vector<Pose2> pose = rest_link_poses(p);
  for (size_t i = 0; i < p.links.size(); ++i) {
    const auto it = std::find_if(r.assembly.begin(), r.assembly.end(), [&](const NamedMesh& m) {
      return m.name == p.links[i].name + "_chassis";
    });
    REQUIRE(it != r.assembly.end());
    const Box3 box = bounding_box(it->mesh);
    CHECK((box.min[0] + box.max[0]) / 2 == Approx(pose[i].position.x * 1000).margin(0.5));
    CHECK((box.min[1] + box.max[1]) / 2 == Approx(pose[i].position.y * 1000).margin(0.5));
  }
  for (const Joint& j : p.joints) {
    const auto it = std::find_if(r.assembly.begin(), r.assembly.end(),
                                 [&](const NamedMesh& m) { return m.name == "servo_" + j.name; });
    REQUIRE(it != r.assembly.end());
    CHECK(bounding_box(it->mesh).min[2] ==
          Approx(r.layouts[j.parent].thickness * 1000).margin(1e-3));
  }
}
