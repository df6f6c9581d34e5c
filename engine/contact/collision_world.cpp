#include "engine/contact/collision_world.h"

#include <algorithm>
#include <cmath>

namespace squama {

namespace {

bool joined(const Project& p, int a, int b) {
  for (const Joint& j : p.joints)
    if ((j.parent == a && j.child == b) || (j.parent == b && j.child == a)) return true;
  return false;
}

bool listed(const std::vector<std::array<int, 2>>& pairs, int a, int b) {
  return std::find(pairs.begin(), pairs.end(), std::array<int, 2>{a, b}) != pairs.end();
}

// `length` cut into n equal pieces of at most kObstaclePiece.
int piece_count(double length) {
  return std::max(1, static_cast<int>(std::ceil(length / kObstaclePiece - 1e-9)));
}

}  // namespace

std::vector<ConvexShape> object_shapes(const WorldObject& o, Vec2 com) {
  std::vector<ConvexShape> out;
  for (const ObjectPart& part : o.parts) {
    const Vec2 c = part.center - com;
    if (part.shape == PartShape::box) {
      out.push_back(box_shape({0.5 * part.size.x, 0.5 * part.size.y}, c, part.angle));
    } else {
      constexpr double core = 1e-4;
      ConvexShape s = box_shape({0.5 * part.length + 1e-6, core}, c, part.angle);
      s.radius = part.radius - core;
      s.bound += s.radius;
      out.push_back(s);
    }
  }
  return out;
}

CollisionWorld build_collision_world(const Project& p) {
  CollisionWorld w;
  w.link_count = static_cast<int>(p.links.size());
  for (const Link& l : p.links) w.bodies.push_back({box_shape({0.5 * l.length, 0.5 * l.width})});
  const WorldSettings& world = p.world;
  for (const WorldObject& o : world.objects)
    w.bodies.push_back(object_shapes(o, object_mass(o).com));
  for (const std::vector<ConvexShape>& parts : w.bodies) {
    double b = 0.0;
    for (const ConvexShape& s : parts) b = std::max(b, s.bound);
    w.bound.push_back(b);
  }
  for (int a = 0; a < w.body_count(); ++a)
    for (int b = a + 1; b < w.body_count(); ++b) {
      bool allowed = true;  // objects touch everything
      if (b < w.link_count)
        allowed = listed(world.collide_pairs, a, b) ||
                  (world.self_collision && !joined(p, a, b) && !listed(world.ignore_pairs, a, b));
      if (allowed) w.body_pairs.push_back({a, b});
    }
  const std::vector<Obstacle> obstacles = static_obstacles(world);
  for (size_t k = 0; k < obstacles.size(); ++k) {
    const Obstacle& o = obstacles[k];
    Vec2 from, to;
    double half_width = 0.0, angle = 0.0;
    if (o.shape == ObstacleShape::box) {
      // Cut along the longer side.
      angle = o.size.x >= o.size.y ? o.angle : o.angle + 0.5 * M_PI;
      const double length = std::max(o.size.x, o.size.y);
      half_width = 0.5 * std::min(o.size.x, o.size.y);
      const Vec2 axis = rotate({0.5 * length, 0.0}, angle);
      from = o.center - axis;
      to = o.center + axis;
    } else {
      from = o.from;
      to = o.to;
      angle = std::atan2(to.y - from.y, to.x - from.x);
    }
    const double length = norm(to - from);
    const int n = piece_count(length);
    for (int i = 0; i < n; ++i) {
      const Vec2 c = from + ((i + 0.5) / n) * (to - from);
      const double half = 0.5 * length / n;
      w.static_pose.push_back(pose2(c, angle));
      w.static_obstacle.push_back(static_cast<int>(k));
      if (o.shape == ObstacleShape::box)
        w.statics.push_back(box_shape({half, half_width}));
      else
        w.statics.push_back(segment_shape({-half, 0.0}, {half, 0.0}));
    }
  }
  return w;
}

void find_contacts(const CollisionWorld& w, const std::vector<Pose2>& pose,
                   const std::vector<double>& margin, std::vector<BodyContact>& out) {
  out.clear();
  ContactManifold m;
  auto add = [&](int a, int b) {
    for (int i = 0; i < m.count; ++i) out.push_back({a, b, m.point[i], m.normal, m.separation[i]});
  };
  // Bounding circles first: most pairs are far apart.
  for (const auto& [a, b] : w.body_pairs) {
    const double reach = w.bound[a] + w.bound[b] + margin[a] + margin[b];
    const Vec2 d = pose[b].p - pose[a].p;
    if (dot(d, d) > reach * reach) continue;
    for (const ConvexShape& sa : w.bodies[a])
      for (const ConvexShape& sb : w.bodies[b])
        if (collide(sa, pose[a], sb, pose[b], margin[a] + margin[b], m)) add(a, b);
  }
  for (size_t k = 0; k < w.statics.size(); ++k)
    for (int l = 0; l < w.body_count(); ++l) {
      const double reach = w.statics[k].bound + w.bound[l] + margin[l];
      const Vec2 d = pose[l].p - w.static_pose[k].p;
      if (dot(d, d) > reach * reach) continue;
      // The piece as A: Box2D then works in the piece's small frame. The
      // normal is flipped to point from the body to the obstacle.
      for (const ConvexShape& s : w.bodies[l]) {
        if (!collide(w.statics[k], w.static_pose[k], s, pose[l], margin[l], m)) continue;
        m.normal = -m.normal;
        add(l, -1 - static_cast<int>(k));
      }
    }
}

}  // namespace squama
