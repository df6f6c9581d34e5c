#include "engine/model/maze_route.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace squama {

std::optional<GridCell> find_cell(const WallGrid& grid, char mark) {
  for (int r = 0; r < grid.row_count(); ++r)
    for (int c = 0; c < grid.column_count(); ++c)
      if (grid.rows[r][c] == mark) return GridCell{r, c};
  return std::nullopt;
}

std::optional<GridCell> cell_at(const WallGrid& grid, Vec2 p) {
  if (grid.empty() || !(grid.cell > 0)) return std::nullopt;
  const double fc = std::floor((p.x - grid.origin.x) / grid.cell);
  const double fr = std::floor((p.y - grid.origin.y) / grid.cell);
  if (!(fc >= 0 && fc < grid.column_count() && fr >= 0 && fr < grid.row_count()))
    return std::nullopt;
  return GridCell{grid.row_count() - 1 - static_cast<int>(fr), static_cast<int>(fc)};
}

bool is_free(const WallGrid& grid, GridCell c) {
  return c.row >= 0 && c.row < grid.row_count() && c.column >= 0 &&
         c.column < grid.column_count() && grid.rows[c.row][c.column] != '#';
}

std::vector<GridCell> grid_path(const WallGrid& grid, GridCell from, GridCell to) {
  if (!is_free(grid, from) || !is_free(grid, to)) return {};
  const int columns = grid.column_count();
  auto index = [&](GridCell c) { return c.row * columns + c.column; };
  std::vector<int> parent(static_cast<size_t>(grid.row_count()) * columns, -2);
  std::deque<GridCell> queue{from};
  parent[index(from)] = -1;
  constexpr int dr[4] = {-1, 1, 0, 0}, dc[4] = {0, 0, -1, 1};
  while (!queue.empty()) {
    const GridCell c = queue.front();
    queue.pop_front();
    if (c == to) break;
    for (int k = 0; k < 4; ++k) {
      const GridCell n{c.row + dr[k], c.column + dc[k]};
      if (!is_free(grid, n) || parent[index(n)] != -2) continue;
      parent[index(n)] = index(c);
      queue.push_back(n);
    }
  }
  if (parent[index(to)] == -2) return {};
  std::vector<GridCell> path;
  for (int i = index(to); i >= 0; i = parent[i]) path.push_back({i / columns, i % columns});
  return {path.rbegin(), path.rend()};
}

std::vector<Vec2> route_waypoints(const WallGrid& grid, const std::vector<GridCell>& path,
                                  double spacing) {
  std::vector<Vec2> out;
  if (path.size() < 2) return out;
  // The corners: the start, every cell where the direction changes, the end.
  std::vector<Vec2> corners{grid.cell_center(path[0].row, path[0].column)};
  for (size_t i = 1; i + 1 < path.size(); ++i) {
    const int r0 = path[i].row - path[i - 1].row, c0 = path[i].column - path[i - 1].column;
    const int r1 = path[i + 1].row - path[i].row, c1 = path[i + 1].column - path[i].column;
    if (r0 != r1 || c0 != c1) corners.push_back(grid.cell_center(path[i].row, path[i].column));
  }
  corners.push_back(grid.cell_center(path.back().row, path.back().column));
  for (size_t i = 1; i < corners.size(); ++i) {
    const Vec2 a = corners[i - 1], b = corners[i];
    const int pieces = std::max(1, static_cast<int>(std::ceil(norm(b - a) / spacing - 1e-9)));
    for (int k = 1; k <= pieces; ++k) out.push_back(a + (double(k) / pieces) * (b - a));
  }
  return out;
}

double polyline_length(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += norm(points[i] - points[i - 1]);
  return length;
}

std::optional<MazeRoute> project_route(const Project& p) {
  const WallGrid& grid = p.world.grid;
  const std::optional<GridCell> start = find_cell(grid, 'S'), exit = find_cell(grid, 'E');
  if (!start || !exit) return std::nullopt;
  MazeRoute route;
  route.cells = grid_path(grid, *start, *exit);
  if (route.cells.empty()) return std::nullopt;
  route.start = grid.cell_center(start->row, start->column);
  route.spacing = p.task.target_distance > 0 ? p.task.target_distance : p.body_length();
  route.waypoints = route_waypoints(grid, route.cells, route.spacing);
  std::vector<Vec2> line{route.start};
  line.insert(line.end(), route.waypoints.begin(), route.waypoints.end());
  route.length = polyline_length(line);
  return route;
}

}  // namespace squama
