// Everything a planar robot can touch besides the ground, compiled from a
// project: the moving bodies (one box per link, then the world's objects,
// each a few convex parts in a frame at its centre of mass), the static
// obstacles cut into short pieces (each in its own frame, so Box2D's single
// precision sees small numbers), and the pairs of bodies that may touch.
#pragma once

#include <array>
#include <vector>

#include "engine/contact/collide.h"
#include "engine/model/project.h"

namespace squama {

struct CollisionWorld {
  int link_count = 0;
  std::vector<std::vector<ConvexShape>>
      bodies;                        // per body (links, then objects): its parts in its frame
  std::vector<double> bound;         // per body: max part bound about its frame origin
  std::vector<ConvexShape> statics;  // obstacle pieces, each in its own frame
  std::vector<Pose2> static_pose;
  std::vector<int> static_obstacle;  // per piece: index into static_obstacles(project.world)
  std::vector<std::array<int, 2>> body_pairs;  // bodies that may touch, smaller index first

  bool empty() const { return statics.empty() && body_pairs.empty(); }
  int body_count() const { return static_cast<int>(bodies.size()); }
};

// Longest obstacle piece, m: float resolution at this size is ~1e-8 m.
constexpr double kObstaclePiece = 0.2;

// An object's parts as convex shapes in a frame at its centre of mass `com`
// (given in the object's frame); a capsule is a 0.2 mm wide box rounded by
// the rest of its radius.
std::vector<ConvexShape> object_shapes(const WorldObject& object, Vec2 com);

CollisionWorld build_collision_world(const Project& project);

// One contact point between body `a` and body `b` (b = -1 - piece for a static
// piece): the normal points from a to b.
struct BodyContact {
  int a = -1;
  int b = -1;
  Vec2 point;
  Vec2 normal;
  double separation = 0.0;
};

// A contact as the simulator sees it: fn, the normal force on b (minus it on
// a) at the end of the step as estimated for friction, and ft, the friction
// force on b along the normal turned +90 deg, N.
struct BodyContactForce {
  BodyContact contact;
  double fn = 0.0;
  double ft = 0.0;
};

// Contacts of every pair closer than the sum of both sides' margins (per body,
// m: how far it can move in one step; statics have none), for bodies at `pose`.
void find_contacts(const CollisionWorld& world, const std::vector<Pose2>& pose,
                   const std::vector<double>& margin, std::vector<BodyContact>& out);

}  // namespace squama
