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

// A movable rigid object: one or more parts (boxes and capsules) of uniform
// areal density in its frame, resting on the ground with isotropic friction
// (the same law and code as a link's) and touching links, walls and objects.
enum class PartShape { box, capsule };

struct ObjectPart {
  PartShape shape = PartShape::box;
  Vec2 center;          // m, in the object's frame
  double angle = 0.0;   // rad
  Vec2 size;            // box: full sides, m
  double length = 0.0;  // capsule: between the centres of its end circles, m
  double radius = 0.0;  // capsule, m

  double area() const;
  SQUAMA_DEFAULT_EQUALITY(ObjectPart);
};

struct WorldObject {
  std::string name;
  std::vector<ObjectPart> parts;
  double mass = 0.1;              // kg
  double friction = 0.5;          // isotropic ground coefficient
  Vec2 position;                  // m, the object's frame origin in the world
  double heading = 0.0;           // rad
  Vec2 velocity;                  // m/s, of the frame origin
  double angular_velocity = 0.0;  // rad/s
  int line = 0;

  SQUAMA_DEFAULT_EQUALITY(WorldObject);
};

// Uniform areal density: the centre of mass in the object's frame and the
// moment of inertia about it (z axis).
struct PlanarMass {
  Vec2 com;
  double inertia = 0.0;  // kg m^2
};
PlanarMass object_mass(const WorldObject& object);

// Ground contact points of one part in the object's frame, with their share of
// the part's area: 2 x 2 Gauss points of its rectangle (a capsule's of equal
// area), which reproduce a uniformly loaded rectangle's friction moment.
struct GroundPoint {
  Vec2 at;
  double share = 0.0;
};
std::vector<GroundPoint> part_ground_points(const ObjectPart& part);

struct WorldSettings {
  std::vector<Obstacle> obstacles;
  WallGrid grid;
  std::vector<WorldObject> objects;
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
