#include "engine/contact/convex_shape.h"

#include <algorithm>
#include <cmath>

namespace squama {

Pose2 pose2(Vec2 p, double angle) {
  return {p, std::cos(angle), std::sin(angle)};
}

ConvexShape box_shape(Vec2 h, Vec2 center, double angle) {
  const Pose2 x = pose2(center, angle);
  ConvexShape s;
  const Vec2 corners[4] = {{-h.x, -h.y}, {h.x, -h.y}, {h.x, h.y}, {-h.x, h.y}};
  const Vec2 normals[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  for (int i = 0; i < 4; ++i) {
    s.vertices.push_back(x.apply(corners[i]));
    s.normals.push_back(x.rotate_only(normals[i]));
    s.bound = std::max(s.bound, norm(s.vertices.back()));
  }
  return s;
}

ConvexShape segment_shape(Vec2 a, Vec2 b) {
  ConvexShape s;
  s.vertices = {a, b};
  s.bound = std::max(norm(a), norm(b));
  return s;
}

}  // namespace squama
