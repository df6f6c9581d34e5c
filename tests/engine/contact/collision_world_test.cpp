// The collision world of a project: long obstacles cut into short pieces
// that cover them, and contacts found only within the margins.
#include "engine/contact/collision_world.h"

#include <catch2/catch.hpp>

using namespace squama;

namespace {

Project one_link() {
  Project p;
  Link l;
  l.name = "box";
  l.length = 0.1;
  l.width = 0.05;
  p.links.push_back(l);
  return p;
}

}  // namespace

TEST_CASE("collision world: a 1 m wall becomes 5 pieces of 0.2 m that tile it") {
  Project p = one_link();
  Obstacle wall;
  wall.center = {0.5, 0.2};
  wall.size = {0.04, 1.0};  // long along y
  p.world.obstacles.push_back(wall);
  const CollisionWorld w = build_collision_world(p);
  REQUIRE(w.statics.size() == 5);
  for (size_t k = 0; k < 5; ++k) {
    CHECK(w.static_obstacle[k] == 0);
    CHECK(w.static_pose[k].p.x == Approx(0.5));
    CHECK(w.static_pose[k].p.y == Approx(0.2 - 0.5 + 0.1 + 0.2 * static_cast<double>(k)).margin(1e-12));
    CHECK(w.statics[k].bound == Approx(std::hypot(0.1, 0.02)));
  }
  CHECK(w.body_pairs.empty());  // one link
}

TEST_CASE("collision world: a link reaches a wall only within its margin, the normal points into the wall") {
  Project p = one_link();
  Obstacle seg;
  seg.shape = ObstacleShape::segment;
  seg.from = {0.06, -1.0};
  seg.to = {0.06, 1.0};
  p.world.obstacles.push_back(seg);
  const CollisionWorld w = build_collision_world(p);
  std::vector<BodyContact> found;
  // The link's face inside one 0.2 m piece of the 2 m segment.
  find_contacts(w, {pose2({0, 0.1}, 0)}, {0.005}, found);
  CHECK(found.empty());  // 10 mm away
  find_contacts(w, {pose2({0, 0.1}, 0)}, {0.02}, found);
  REQUIRE(found.size() == 2);
  for (const BodyContact& c : found) {
    CHECK(c.a == 0);
    CHECK(c.b < 0);
    CHECK(c.normal.x == Approx(1.0).margin(1e-6));
    CHECK(c.separation == Approx(0.01).margin(1e-7));
  }
}
