// A maze's route (paper Sec. 8.1, Fig. 7): the shortest path of free cells of
// a wall grid from its start 'S' to its exit 'E' (breadth-first search, four
// neighbours), and the waypoints a point-navigation controller follows along
// it, about one body length apart.
#pragma once

#include <optional>
#include <vector>

#include "engine/model/project.h"
#include "engine/model/world.h"
#include "engine/util/vec2.h"

namespace squama {

struct GridCell {
  int row = 0;
  int column = 0;
  SQUAMA_DEFAULT_EQUALITY(GridCell);
};

// The cell marked `mark` ('S' or 'E'), if the grid has one.
std::optional<GridCell> find_cell(const WallGrid& grid, char mark);
// The cell containing world point `p`, if inside the grid.
std::optional<GridCell> cell_at(const WallGrid& grid, Vec2 p);
bool is_free(const WallGrid& grid, GridCell c);

// The shortest 4-connected path of free cells from `from` to `to`, both
// included; empty when none exists. Ties break in a fixed neighbour order
// (up, down, left, right), so the path is a pure function of the grid.
std::vector<GridCell> grid_path(const WallGrid& grid, GridCell from, GridCell to);

// Waypoints along a cell path, world coordinates: every cell where the path
// turns, the last cell, and on each straight run between them equally spaced
// points at most `spacing` apart. The first cell (the start) is not a
// waypoint.
std::vector<Vec2> route_waypoints(const WallGrid& grid, const std::vector<GridCell>& path,
                                  double spacing);

// The length of the polyline through `points`.
double polyline_length(const std::vector<Vec2>& points);

struct MazeRoute {
  std::vector<GridCell> cells;  // 'S' to 'E'
  std::vector<Vec2> waypoints;  // world, m; the last one is the exit's centre
  Vec2 start;                   // the start cell's centre
  double spacing = 0.0;         // m
  double length = 0.0;          // m, start through every waypoint
};

// The route of a project's [world.grid] when it marks 'S' and 'E' and a path
// joins them; waypoints spaced by task.target_distance (0: one body length).
std::optional<MazeRoute> project_route(const Project& project);

}  // namespace squama
