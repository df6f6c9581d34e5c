#include "engine/model/rest_pose.h"

#include <catch2/catch.hpp>

#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;

namespace {

Project three_link() {
  return read_project(test::project_path("three_link_square_rearward.toml").string(), test::shipped_scales());
}

void check_pose(const LinkPose& q, double x, double y, double theta) {
  CHECK(q.x == Approx(x).margin(1e-12));
  CHECK(q.y == Approx(y).margin(1e-12));
  CHECK(q.theta == Approx(theta).margin(1e-12));
}

}  // namespace

TEST_CASE("rest_pose: a straight chain trails the head along -x, ends touching") {
  auto q = rest_poses(three_link());
  REQUIRE(q.size() == 3);
  check_pose(q[0], 0, 0, 0);
  check_pose(q[1], -0.1, 0, 0);
  check_pose(q[2], -0.2, 0, 0);
}

TEST_CASE("rest_pose: rest angles turn children and anchors coincide") {
  Project p = three_link();
  p.joints[0].rest_angle = deg_to_rad(90);
  p.joints[1].rest_angle = deg_to_rad(-45);
  auto q = rest_poses(p);
  check_pose(q[1], -0.05, -0.05, kPi / 2);
  CHECK(q[2].theta == Approx(kPi / 4));
  for (const Joint& j : p.joints) {
    Vec2 a = q[j.parent].to_world(j.parent_anchor), b = q[j.child].to_world(j.child_anchor);
    CHECK(norm(a - b) < 1e-12);
  }
}

TEST_CASE("rest_pose: the initial state places the root, or the named link of a body") {
  Project p = three_link();
  p.initial.all.position = {1, 2};
  p.initial.all.heading = kPi / 2;
  auto q = rest_poses(p);
  check_pose(q[0], 1, 2, kPi / 2);
  check_pose(q[2], 1, 1.8, kPi / 2);

  BodyInitial tail;
  tail.link = "tail";
  tail.link_index = 2;
  tail.position = {0.5, 0};
  tail.heading = kPi;
  p.initial.bodies.push_back(tail);
  q = rest_poses(p);
  check_pose(q[2], 0.5, 0, kPi);
  check_pose(q[0], 0.3, 0, kPi);  // facing -x, the head leads the tail by 0.2 m
}

TEST_CASE("rest_pose: separate bodies each sit at their own initial position") {
  Project p = read_project(test::project_path("fig4_boxes.toml").string(), test::shipped_scales());
  auto q = rest_poses(p);
  REQUIRE(q.size() == 8);
  for (const BodyInitial& b : p.initial.bodies)
    CHECK(norm(q[b.link_index].origin() - b.position) < 1e-12);
}
