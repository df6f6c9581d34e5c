// A convex collision shape in its body's frame: a polygon (three or more
// vertices, counter-clockwise) or a segment (two), optionally rounded by a
// radius. Plain data; engine/contact/collide.h turns a pair into contact points.
#pragma once

#include <vector>

#include "engine/util/vec2.h"

namespace squama {

struct ConvexShape {
  std::vector<Vec2> vertices;  // m, counter-clockwise
  std::vector<Vec2> normals;   // polygon: outward unit normal of edge i (vertex i to i + 1)
  double radius = 0.0;         // m, rounding
  double bound = 0.0;          // m, max |vertex| + radius: a circle about the frame origin

  bool segment() const { return vertices.size() == 2; }
};

// A rectangle of the given half sizes centred on `center`, its x axis at `angle`.
ConvexShape box_shape(Vec2 half_size, Vec2 center = {}, double angle = 0.0);
ConvexShape segment_shape(Vec2 a, Vec2 b);

// A planar rigid transform: position and the cosine and sine of the heading.
struct Pose2 {
  Vec2 p;
  double c = 1.0;
  double s = 0.0;

  Vec2 apply(Vec2 local) const { return p + rotate(local, c, s); }
  Vec2 rotate_only(Vec2 local) const { return rotate(local, c, s); }
};

Pose2 pose2(Vec2 p, double angle);

}  // namespace squama
