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
