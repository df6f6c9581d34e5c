// A wall grid's cells and walls in world coordinates.
#include "engine/model/world.h"

#include <catch2/catch.hpp>

using namespace squama;

TEST_CASE("world: grid cells are centred from the bottom-left corner, row 0 on top") {
  WallGrid g;
  g.cell = 0.5;
  g.origin = {-1.0, 0.0};
  g.rows = {"#.#", "..."};
  CHECK(g.cell_center(1, 0).x == Approx(-0.75));
  CHECK(g.cell_center(1, 0).y == Approx(0.25));
  CHECK(g.cell_center(0, 2).y == Approx(0.75));
  const std::vector<Obstacle> walls = grid_walls(g);
  REQUIRE(walls.size() == 2);
  CHECK(walls[1].center.x == Approx(0.25));
  CHECK(walls[1].size.x == Approx(0.5));
  WorldSettings w;
  w.grid = g;
  w.obstacles.push_back(Obstacle{});
  CHECK(static_obstacles(w).size() == 3);
}

TEST_CASE("world: object mass properties for uniform areal density") {
  WorldObject disc;
  disc.mass = 0.2;
  ObjectPart c;
  c.shape = PartShape::capsule;
  c.radius = 0.03;
  disc.parts = {c};  // a capsule of length 0 is a disc: m r^2 / 2
  CHECK(object_mass(disc).inertia == Approx(0.5 * 0.2 * 0.03 * 0.03));
  WorldObject tee;
  tee.mass = 0.4;
  ObjectPart bar, stem;
  bar.size = {0.1, 0.02};
  stem.center = {0.0, -0.06};
  stem.size = {0.02, 0.1};
  tee.parts = {bar, stem};  // equal areas: the centre of mass halfway
  const PlanarMass m = object_mass(tee);
  CHECK(m.com.x == Approx(0.0).margin(1e-15));
  CHECK(m.com.y == Approx(-0.03));
  const double own = 0.2 * (0.1 * 0.1 + 0.02 * 0.02) / 12.0;
  CHECK(m.inertia == Approx(2 * own + 2 * 0.2 * 0.03 * 0.03));
  for (const ObjectPart& part : tee.parts) {
    double share = 0.0;
    for (const GroundPoint& g : part_ground_points(part)) share += g.share;
    CHECK(share == Approx(1.0));
  }
}
