// One environment of the planar kernel: its state (q, u, servo setpoints and
// integrals, targets, design) and the fixed work space of a step. Plain data
// of fixed size, as MuJoCo's mjData: nothing is allocated while stepping.
#pragma once

#include <array>
#include <vector>

#include "engine/contact/collision_world.h"
#include "engine/sim/kernel/kernel_model.h"

namespace squama::kernel {

// Per ground contact, what the force pass computed (world frame): the
// implicit friction terms reuse it.
struct GroundSample {
  Vec2 point;          // m
  Vec2 velocity;       // m/s, sliding velocity
  Vec2 unit_force;     // force = fn * s(|v|) * unit_force
  Vec2 force;          // N
  double fn = 0.0;     // N
  double speed = 0.0;  // m/s, |velocity|
  double root = 0.0;   // sqrt(|v|^2 + eps^2)
};

// One active body contact (as engine/sim/body_contact.h's samples).
struct ContactSample {
  int a = -1, b = -1;
  Vec2 point, normal;
  double separation = 0.0;
  double vn = 0.0, vt = 0.0;
  double damping = 0.0;
  double fn = 0.0, ft = 0.0;
  double friction_slope = 0.0;
  double friction_normal = 0.0;
};

struct State {
  // The state proper.
  std::array<double, kMaxDofs> q{}, u{};
  std::array<double, kMaxLinks> setpoint{}, integral{}, targets{};
  std::array<Vec2, kMaxBodies>
      design{};  // per body: cos, sin of the scale orientation (objects: 1, 0)
  double time = 0.0;
  long steps = 0;

  // Kinematics at (q, u), valid while `kinematics_valid`.
  bool kinematics_valid = false;
  std::array<Pose2, kMaxBodies> pose{};       // origin and rotation (cos, sin)
  std::array<Vec2, kMaxBodies> velocity{};    // of the origin, m/s
  std::array<double, kMaxBodies> omega{};     // rad/s
  std::array<Vec2, kMaxLinks> joint_world{};  // hinge locations, m

  // Work space of a step.
  bool record_terms =
      false;  // also form the bare mass matrix into `mass` (engine equivalence tests)
  std::array<Vec2, kMaxBodies> frame{};  // per body: its scale frame in the world
  std::array<Vec2, kMaxBodies> accel{};  // per body: its origin's bias acceleration
  std::array<std::array<double, 9>, kMaxBodies> composite{};  // per body: its subtree's 3 x 3 block
  std::array<Vec2, kMaxBodies> force{};     // applied minus inertial, at the origin
  std::array<double, kMaxBodies> torque{};  // about the origin
  std::array<double, kMaxDofs> f{}, rhs{}, du{};
  std::array<double, kMaxDofs * kMaxDofs> mass{}, system{}, lu{};  // row-major nu x nu
  std::array<int, kMaxDofs> pivot{};
  std::array<double, kMaxLinks> stiffness{};
  std::array<GroundSample, kMaxGroundContacts> ground{};
  int contact_count = 0;
  std::array<ContactSample, kMaxBodyContacts> contact{};
  std::array<std::array<double, kMaxDofs>, kMaxBodyContacts> contact_jn{}, contact_jt{};
  std::array<char, kMaxBodyContacts> contact_on{};
  std::array<double, kMaxBodyContacts> contact_used{};
  // find_contacts' interface (reserved once: no allocation while stepping).
  std::vector<Pose2> contact_pose;
  std::vector<double> contact_margin;
  std::vector<BodyContact> found;
};

}  // namespace squama::kernel
