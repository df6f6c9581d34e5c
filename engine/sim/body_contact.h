// Planar contact between bodies (links with links, links with static
// obstacles): a Simbody Force::Custom that finds the contact points
// (engine/contact/, Box2D's manifolds) and applies penalty normal forces with
// damping plus Coulomb friction, and the stepper's implicit terms for them.
//
// The normal force looks one step ahead: fn = max(0, -k g - (c + k h) v_n)
// for gap g and separating speed v_n, i.e. the penalty on the gap at the end
// of the step, so contacts are found within a speculative margin of how far
// the bodies can move in a step and a body at any speed up to
// simulation.max_speed stops at the surface instead of tunnelling. Treated
// implicitly in v_n (A += h (c + k h) Jn^T Jn), the end-of-step force is that
// of the penalty spring-damper -k g - c v_n at the end-of-step state.
// Simbody side: engine/sim/*.cpp only.
#pragma once

#include "engine/contact/collision_world.h"
#include "engine/sim/sim_model_impl.h"
#include "engine/sim/sim_state.h"

namespace squama {

// One active contact as the element applied it (world frame). The force on
// link b (and minus it on link a) is fn * normal + ft * tangent, tangent =
// normal turned +90 deg; b < 0 is a static obstacle piece.
struct BodyContactSample {
  int a = -1, b = -1;
  Vec2 point, normal;
  double separation = 0.0;       // m, negative = overlap
  double vn = 0.0, vt = 0.0;     // m/s, b relative to a at the point
  double damping = 0.0;          // N*s/m, c + k h: the normal force's slope in -v_n
  double fn = 0.0, ft = 0.0;     // N
  double friction_slope = 0.0;   // N*s/m, -d ft / d vt
  double friction_normal = 0.0;  // N, the normal force ft was computed for
};

class BodyContactElement : public SimTK::Force::Custom::Implementation {
 public:
  BodyContactElement(const SimModel& model, const SimModelImpl& impl, const CollisionWorld& world)
      : model_(model), impl_(impl), world_(world) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& state) const override;

  // The active contacts, for a state realized to Dynamics.
  const std::vector<BodyContactSample>& samples(const SimTK::State& state) const;

 private:
  const SimModel& model_;
  const SimModelImpl& impl_;
  const CollisionWorld& world_;
  mutable SimTK::CacheEntryIndex cache_;
};

// A += c (damping Jn^T Jn + friction_slope Jt^T Jt) per active contact, with
// the rows kept in s for release_pulling_contacts (c = h, or gamma h in ROS2).
void add_implicit_body_contact(const SimModel& model, double c, SimState& s);

// Implicit Euler, after A du = rhs was solved: each contact's end-of-step
// normal force is fn - h damping Jn du. A contact where it would pull is taken
// out of A and rhs (its force with it); elsewhere friction is rescaled to it.
// Then A du = rhs is solved again, up to four rounds until nothing changes.
void settle_body_contacts(const SimModel& model, double h, SimState& s);

}  // namespace squama
