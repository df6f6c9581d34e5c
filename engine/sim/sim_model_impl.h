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
  std::vector<SimTK::MobilizedBodyIndex> link_body;  // per link
  std::vector<SimTK::UIndex> joint_u;                // per joint, global U index
  std::vector<SimTK::QIndex> joint_q;                // per joint, global Q index
  const FrictionElement* friction = nullptr;         // owned by the force subsystem
  const ServoElement* servo = nullptr;
  const BodyContactElement* body_contact = nullptr;  // none: nothing to touch
  int nu = 0;
  // Per link: the joints from it up to its body's root (nearest first), and
  // the root's first U index (Planar: omega, vx, vy).
  std::vector<std::vector<int>> joints_to_root;
  std::vector<int> root_u;
};

}  // namespace squama
