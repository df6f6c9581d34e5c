#include <catch2/catch.hpp>

#include <cmath>

#include "engine/io/data_dir.h"
#include "engine/model/maze_route.h"
#include "engine/parsing/project_reader.h"
#include "test_paths.h"

using namespace squama;

namespace {

WallGrid grid(std::vector<std::string> rows, double cell = 0.5) {
  WallGrid g;
  g.cell = cell;
  g.rows = std::move(rows);
  return g;
}

bool adjacent(GridCell a, GridCell b) {
  return std::abs(a.row - b.row) + std::abs(a.column - b.column) == 1;
}

// Every point of the polyline at 1 mm steps lies in a free cell.
bool stays_free(const WallGrid& g, const std::vector<Vec2>& line) {
  for (size_t i = 1; i < line.size(); ++i) {
    const int n = static_cast<int>(std::ceil(norm(line[i] - line[i - 1]) / 1e-3));
    for (int k = 0; k <= n; ++k) {
      const std::optional<GridCell> c = cell_at(g, line[i - 1] + (double(k) / n) * (line[i] - line[i - 1]));
      if (!c || !is_free(g, *c)) return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("maze route: cell_at inverts cell_center, rows counted from the top") {
  WallGrid g = grid({"#####", "#S.E#", "#####"}, 0.4);
  g.origin = {-1.0, 2.0};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 5; ++c) CHECK(cell_at(g, g.cell_center(r, c)) == GridCell{r, c});
  CHECK(g.cell_center(0, 0).y > g.cell_center(2, 0).y);
  CHECK_FALSE(cell_at(g, {-1.01, 2.1}));
  CHECK_FALSE(cell_at(g, {0.0, 3.21}));
  CHECK(find_cell(g, 'S') == GridCell{1, 1});
  CHECK(find_cell(g, 'E') == GridCell{1, 3});
  CHECK_FALSE(find_cell(grid({"#..#"}), 'S'));
}

TEST_CASE("maze route: BFS gives the shortest path of adjacent free cells, or none") {
  // Two ways round the block in the middle: the short one goes over the top.
  const WallGrid g = grid({"#########",
                           "#S......#",
                           "#.#####.#",
                           "#.#####.#",
                           "#.#####E#",
                           "#.#####.#",
                           "#.......#",
                           "#########"});
  const std::vector<GridCell> path = grid_path(g, {1, 1}, {4, 7});
  REQUIRE(path.size() == 10);  // 6 right, 3 down, plus the start
  CHECK(path.front() == GridCell{1, 1});
  CHECK(path.back() == GridCell{4, 7});
  for (size_t i = 1; i < path.size(); ++i) {
    CHECK(adjacent(path[i - 1], path[i]));
    CHECK(is_free(g, path[i]));
  }
  // A wall across the only corridor: no path at all.
  const WallGrid closed = grid({"#######", "#S.#.E#", "#######"});
  CHECK(grid_path(closed, {1, 1}, {1, 5}).empty());
  CHECK(grid_path(closed, {1, 1}, {0, 0}).empty());  // a wall cell as the goal
  CHECK(grid_path(closed, {1, 1}, {1, 1}).size() == 1);
}

TEST_CASE("maze route: waypoints keep every corner, are at most the spacing apart and stay in "
          "the corridor") {
  const WallGrid g = grid({"#######",
                           "#.S...#",
                           "#####.#",
                           "#.....#",
                           "#.#####",
                           "#....E#",
                           "#######"},
                          0.6);
  const std::vector<GridCell> path = grid_path(g, {1, 2}, {5, 5});
  REQUIRE(path.size() == 16);
  for (double spacing : {0.5, 0.6, 1.0, 2.5}) {
    const std::vector<Vec2> w = route_waypoints(g, path, spacing);
    std::vector<Vec2> line{g.cell_center(1, 2)};
    line.insert(line.end(), w.begin(), w.end());
    CHECK(polyline_length(line) == Approx(15 * 0.6));  // the path's 15 steps, corners kept
    for (size_t i = 1; i < line.size(); ++i) CHECK(norm(line[i] - line[i - 1]) <= spacing + 1e-12);
    for (GridCell corner : {GridCell{1, 5}, GridCell{3, 5}, GridCell{3, 1}, GridCell{5, 1}}) {
      const Vec2 c = g.cell_center(corner.row, corner.column);
      bool found = false;
      for (Vec2 p : w) found = found || norm(p - c) < 1e-12;
      CHECK(found);
    }
    CHECK(norm(w.back() - g.cell_center(5, 5)) < 1e-12);
    CHECK(stays_free(g, line));
  }
}

TEST_CASE("maze route: the shipped maze's route starts at the robot's head and spaces waypoints "
          "one body length apart") {
  const ScaleLibrary scales = ScaleLibrary::load(default_scales_dir());
  const Project p = read_project(test::project_path("robot_i_maze.toml").string(), scales);
  const std::optional<MazeRoute> route = project_route(p);
  REQUIRE(route);
  CHECK(route->spacing == Approx(p.body_length()));
  CHECK(norm(route->start) < 1e-12);  // the grid's origin puts 'S' at (0, 0)
  CHECK(route->length == Approx(15 * 0.6));
  // Straight runs of 3, 2, 4, 2 and 4 cells of 0.6 m, split at most 0.5 m apart.
  CHECK(route->waypoints.size() == 4 + 3 + 5 + 3 + 5);
  Project open = p;
  open.world.grid.rows[2] = "#######";  // wall off the way down
  CHECK_FALSE(project_route(open));
}
