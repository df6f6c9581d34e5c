// Contact points between two convex shapes, from Box2D's b2Collide* routines
// (the only Box2D user in squama). Box2D computes in single precision; the
// pair is expressed in the frame of shape A, so coordinates stay as small as
// the shapes and the gap between them.
#pragma once

#include "engine/contact/convex_shape.h"

namespace squama {

struct ContactManifold {
  Vec2 normal;  // world, unit, from A to B
  int count = 0;
  Vec2 point[2];           // world: midway between the two surfaces
  double separation[2]{};  // m along the normal; negative = overlap
};

// Fills `out` with the points where A and B overlap or are closer than
// `margin` (speculative contacts, for stepping that must not tunnel); returns
// out.count > 0. Two segments never touch (static walls only).
bool collide(const ConvexShape& a, const Pose2& xa, const ConvexShape& b, const Pose2& xb,
             double margin, ContactManifold& out);

}  // namespace squama
