// Simbody side of SimModel. Included only by engine/sim/*.cpp.
#pragma once

#include <vector>

#include "engine/sim/sim_model.h"
#include "engine/sim/simbody_guard.h"

namespace squama {

class FrictionElement;
class ServoElement;
class BodyContactElement;

struct SimModelImpl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<SimTK::MobilizedBodyIndex> link_body;  // per body: the links, then the objects
  std::vector<SimTK::UIndex> joint_u;                // per joint, global U index
  std::vector<SimTK::QIndex> joint_q;                // per joint, global Q index
  const FrictionElement* friction = nullptr;         // owned by the force subsystem
  const ServoElement* servo = nullptr;
  const BodyContactElement* body_contact = nullptr;  // none: nothing to touch
  int nu = 0;
  // Per link: the joints from it up to its body's root (nearest first), and
  // the root's first U index (Planar: omega, vx, vy).
  // (per body, objects included)
  std::vector<std::vector<int>> joints_to_root;
  std::vector<int> root_u;
  std::vector<int> root_of;  // per body: the body index of its root (an object is its own)
};

}  // namespace squama
