// The planar pose of one link: its origin (the link's centre) in the world,
// metres, and its heading (the angle of its +x axis), radians. LinkPose3 is
// the full rigid transform, for contact mode where links also lift and tilt.
#pragma once

#include <array>
#include <cmath>

#include "engine/util/default_equality.h"

#include "engine/util/vec2.h"

namespace squama {

struct LinkPose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 origin() const { return {x, y}; }
  // A point given in the link frame, in world coordinates.
  Vec2 to_world(Vec2 local) const { return origin() + rotate(local, theta); }
  SQUAMA_DEFAULT_EQUALITY(LinkPose);
};

struct LinkPose3 {
  std::array<double, 3> p{};                         // m, the link's centre
  std::array<double, 9> R{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major; column k = link axis k in the world

  std::array<double, 3> to_world(const std::array<double, 3>& local) const {
    return {p[0] + R[0] * local[0] + R[1] * local[1] + R[2] * local[2],
            p[1] + R[3] * local[0] + R[4] * local[1] + R[5] * local[2],
            p[2] + R[6] * local[0] + R[7] * local[1] + R[8] * local[2]};
  }
  // The planar pose of an upright link at height p[2].
  static LinkPose3 from_planar(const LinkPose& q, double z) {
    const double c = std::cos(q.theta), s = std::sin(q.theta);
    return {{q.x, q.y, z}, {c, -s, 0, s, c, 0, 0, 0, 1}};
  }
};

}  // namespace squama
