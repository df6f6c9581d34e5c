// What a planar robot can touch besides the ground: static obstacles (boxes
// and segments) and the robot's own links. SI units; angles in radians.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/util/default_equality.h"
#include "engine/util/vec2.h"

namespace squama {

enum class ObstacleShape { box, segment };

struct Obstacle {
  ObstacleShape shape = ObstacleShape::box;
  // box: centre, full size along its own x and y, and the angle of its x axis
  Vec2 center;
  Vec2 size;
  double angle = 0.0;
  // segment: a zero-thickness wall from `from` to `to`, touched from both sides
  Vec2 from, to;
  int line = 0;

  SQUAMA_DEFAULT_EQUALITY(Obstacle);
};

// Walls from an ASCII grid: '#' is a wall cell, '.', ' ', 'S' and 'E' are
// free ('S' and 'E' mark a maze's start and exit). Row 0 is the top row as
// written; `origin` is the world position of the bottom-left corner of the
// last row.
struct WallGrid {
  double cell = 0.0;  // m, side of a cell; 0 = no grid
  Vec2 origin;
  std::vector<std::string> rows;
  int line = 0;

  bool empty() const { return rows.empty(); }
  int row_count() const { return static_cast<int>(rows.size()); }
  int column_count() const { return rows.empty() ? 0 : static_cast<int>(rows[0].size()); }
  // The centre of cell (row, column), world.
  Vec2 cell_center(int row, int column) const {
    return {origin.x + (column + 0.5) * cell, origin.y + (row_count() - row - 0.5) * cell};
  }
  SQUAMA_DEFAULT_EQUALITY(WallGrid);
};

// The grid's walls as boxes: each row's runs of '#' merged into one box.
std::vector<Obstacle> grid_walls(const WallGrid& grid);

struct WorldSettings {
  std::vector<Obstacle> obstacles;
  WallGrid grid;
  // Links of the robot touch each other, except two links joined by a joint;
  // ignore_pairs removes more pairs, collide_pairs puts jointed pairs back.
  bool self_collision = true;
  std::vector<std::array<int, 2>> ignore_pairs;   // link indices, smaller first
  std::vector<std::array<int, 2>> collide_pairs;  // link indices, smaller first
  // Penalty contact between bodies: normal force k * depth + c * approach
  // speed with c from the damping ratio and the pair's reduced mass, and
  // Coulomb friction with the ground's speed regularization.
  double contact_stiffness = 1e6;      // N/m
  double contact_damping_ratio = 0.5;  // of critical
  double friction = 0.3;               // Coulomb coefficient between bodies
  int line = 0;

  SQUAMA_DEFAULT_EQUALITY(WorldSettings);
};

// The obstacles and then the grid's walls: everything static a link touches.
std::vector<Obstacle> static_obstacles(const WorldSettings& world);

}  // namespace squama
