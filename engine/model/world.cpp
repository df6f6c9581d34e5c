#include "engine/model/world.h"

#include <cmath>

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

double ObjectPart::area() const {
  return shape == PartShape::box ? size.x * size.y : 2.0 * radius * length + M_PI * radius * radius;
}

PlanarMass object_mass(const WorldObject& o) {
  double total = 0.0;
  Vec2 moment;
  for (const ObjectPart& part : o.parts) {
    total += part.area();
    moment = moment + part.area() * part.center;
  }
  PlanarMass out;
  if (!(total > 0)) return out;
  out.com = (1.0 / total) * moment;
  const double density = o.mass / total;
  for (const ObjectPart& part : o.parts) {
    const double m = density * part.area();
    double own = 0.0;  // about the part's own centre
    if (part.shape == PartShape::box) {
      own = m * (part.size.x * part.size.x + part.size.y * part.size.y) / 12.0;
    } else {
      const double r = part.radius, l = part.length;
      const double rect = density * 2.0 * r * l, disc = density * M_PI * r * r;
      // The rectangle, and the two half discs (together one disc's mass) whose
      // centroids sit 4r/(3 pi) beyond the rectangle's ends.
      const double c = 0.5 * l + 4.0 * r / (3.0 * M_PI);
      own = rect * (l * l + 4.0 * r * r) / 12.0 +
            disc * r * r * (0.5 - 16.0 / (9.0 * M_PI * M_PI)) + disc * c * c;
    }
    const Vec2 d = part.center - out.com;
    out.inertia += own + m * dot(d, d);
  }
  return out;
}

std::vector<GroundPoint> part_ground_points(const ObjectPart& part) {
  double lx = part.size.x, ly = part.size.y;
  if (part.shape == PartShape::capsule) {
    ly = 2.0 * part.radius;
    lx = part.length + 0.5 * M_PI * part.radius;  // the capsule's area over its width
  }
  const double a = 1.0 / (2.0 * std::sqrt(3.0));
  std::vector<GroundPoint> out;
  for (double sx : {1.0, -1.0})
    for (double sy : {1.0, -1.0})
      out.push_back({part.center + rotate({sx * a * lx, sy * a * ly}, part.angle), 0.25});
  return out;
}

std::vector<Obstacle> static_obstacles(const WorldSettings& world) {
  std::vector<Obstacle> out = world.obstacles;
  const std::vector<Obstacle> walls = grid_walls(world.grid);
  out.insert(out.end(), walls.begin(), walls.end());
  return out;
}

}  // namespace squama
