#include "engine/model/world.h"

namespace squama {

std::vector<Obstacle> grid_walls(const WallGrid& g) {
  std::vector<Obstacle> out;
  for (int r = 0; r < g.row_count(); ++r) {
    const std::string& row = g.rows[r];
    for (int c = 0; c < static_cast<int>(row.size());) {
      if (row[c] != '#') {
        ++c;
        continue;
      }
      int end = c;
      while (end < static_cast<int>(row.size()) && row[end] == '#') ++end;
      Obstacle o;
      o.shape = ObstacleShape::box;
      const Vec2 first = g.cell_center(r, c), last = g.cell_center(r, end - 1);
      o.center = 0.5 * (first + last);
      o.size = {(end - c) * g.cell, g.cell};
      o.line = g.line;
      out.push_back(o);
      c = end;
    }
  }
  return out;
}

std::vector<Obstacle> static_obstacles(const WorldSettings& world) {
  std::vector<Obstacle> out = world.obstacles;
  const std::vector<Obstacle> walls = grid_walls(world.grid);
  out.insert(out.end(), walls.begin(), walls.end());
  return out;
}

}  // namespace squama
