// The planar pose of one link: its origin (the link's centre) in the world,
// metres, and its heading (the angle of its +x axis), radians.
#pragma once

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

}  // namespace squama
