// The planar kernel's model: the robot of a planar-mode project compiled into
// flat, read-only arrays (as MuJoCo's mjModel), shared by every worker. It is
// the model Simbody runs in planar mode: a floating-base tree of pin joints
// (per root: theta, x, y of its origin; per hinge: its angle, in Simbody's
// coordinate order), LX-16A-class servos, two Gauss friction stations per link
// and the Box2D body contacts. No Simbody header here or in the kernel.
#pragma once

#include <array>
#include <vector>

#include "engine/contact/collision_world.h"
#include "engine/model/model_limits.h"
#include "engine/sim/servo_model.h"
#include "engine/util/vec2.h"

namespace squama {
class SimModel;
}

namespace squama::kernel {

// The largest model the kernel's fixed storage holds: project files are
// refused beyond it (engine/model/model_limits.h, checked by the reader).
constexpr int kMaxLinks = squama::kMaxLinks;
constexpr int kMaxObjects = squama::kMaxObjects;
constexpr int kMaxBodies = kMaxLinks + kMaxObjects;
constexpr int kMaxDofs = 3 * kMaxBodies;                // every body its own root, at worst
constexpr int kMaxGroundContacts = 2 * kMaxLinks + 64;  // the links' stations, then the objects'
constexpr int kMaxBodyContacts = 64;
constexpr int kMaxDepth = kMaxLinks;  // joints from a link to its root

// A friction polygon as the kernel reads it (engine/friction/friction_polygon.h).
struct Polygon {
  int count = 0;
  std::array<Vec2, 8> vertex{};
  double mu0 = 0.0;  // mu_0: the scale of the exact support's tie tolerance
};

struct Body {
  int parent = -1;                         // body index; -1 for a root (Planar: theta, x, y)
  int joint = -1;                          // the hinge to the parent
  int u = 0;                               // first generalized coordinate (a root has three)
  int root = 0;                            // the root body of its tree
  double mass = 0.0;                       // kg
  double inertia = 0.0;                    // kg m^2 about its origin (the centre of mass), z
  Vec2 parent_anchor;                      // m, the hinge in the parent's frame
  Vec2 child_anchor;                       // m, the hinge in this body's frame
  int contact_begin = 0, contact_end = 0;  // its ground contacts in KernelModel::contact
  int depth = 0;                           // joints on the path to the root
  std::array<int, kMaxDepth> path{};       // those joints, nearest first
};

struct GroundContact {
  int body = 0;
  Vec2 local;       // m, body frame
  double fn = 0.0;  // N, the normal force (its share of the weight)
};

struct KernelModel {
  int link_count = 0, object_count = 0, body_count = 0, joint_count = 0, nu = 0;
  double h = 1e-3;               // s, the step
  double eps = 0.01;             // m/s, friction speed regularization
  double inv_temperature = 0.0;  // 1 / the softmax temperature (0: the exact support)
  double max_speed = 50.0;       // m/s, divergence guard
  std::vector<Body> body;        // links (project order), then objects
  std::vector<int> order;        // bodies, every parent before its children
  std::vector<Polygon> polygon;  // per body (objects: isotropic)
  std::vector<GroundContact> contact;
  std::vector<ServoParams> servo;        // per joint
  std::vector<int> joint_u;              // per joint, its coordinate
  std::vector<double> link_half_length;  // per link, m (the divergence guard's reach)
  std::vector<Vec2> object_com;          // per object: its centre of mass in its frame, m
  // Body contact (walls, objects, self-collision); empty: nothing to touch.
  CollisionWorld collision;
  double contact_stiffness = 0.0, contact_damping_ratio = 0.0, contact_friction = 0.0;
};

// Compiles the planar-mode model `sim` describes (its project, contacts,
// polygons, servos, law and collision world). Throws UserError naming the
// project file for a model beyond the kernel's storage.
KernelModel compile_kernel_model(const SimModel& sim);

}  // namespace squama::kernel
