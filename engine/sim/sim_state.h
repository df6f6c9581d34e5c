// The plain per-worker state of one simulation, shared by the stepping
// concerns (initial_state, implicit_step, implicit_friction, divergence,
// link_kinematics) as free functions over (SimModel, SimState), the way
// MuJoCo's engine_* files work on (mjModel, mjData). Simulator owns one.
// Simbody side: included only by engine/sim/*.cpp.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "engine/sim/simbody_guard.h"
#include "engine/sim/planar_mass_matrix.h"
#include "engine/util/vec2.h"

namespace squama {

class SimModel;

struct SimState {
  SimTK::State state;
  std::vector<double> targets;      // servo targets [rad] per joint, within the joint limits
  std::vector<double> orientation;  // the design d_i [rad] per link
  long steps = 0;

  // Work space of a step (sized once by allocate_workspace()).
  SimTK::Matrix M;                      // mass matrix
  SimTK::Vector qdot;                   // contact mode: N(q) u
  SimTK::Vector zero_udot, residual;    // inverse dynamics
  Eigen::MatrixXd A;                    // M + h * implicit servo and friction terms
  Eigen::MatrixXd mass_record;          // implicit Euler: the step's M and generalized
  Eigen::VectorXd force_record;         // force, as Simulator::last_step_terms() reports
  Eigen::VectorXd rhs, du;
  Eigen::MatrixXd Jc;                   // 2 x n contact point Jacobian
  std::vector<int> columns;             // its non-zero columns
  std::vector<Vec2> origin;             // per link origin
  std::vector<PlanarLinkInertia> inertia;  // planar mass matrix inputs
  std::vector<int> joint_u;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  std::vector<Vec2> joint_world;        // joint axis locations
  std::vector<double> stiffness;        // per joint: the implicit servo stiffness of this step
  // rosenbrock2 only: the stages and the state they start from
  Eigen::MatrixXd M0, M1;               // mass matrices at both stages
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_mass;
  Eigen::VectorXd f1, k1u, k2u, a1;     // nu
  Eigen::VectorXd q0, u0, k1q, k2q, qs;  // nq, except u0 (nu); qs: scratch
  std::vector<double> setpoint0, integral0, k1i;
  // body contact (engine/sim/body_contact.h): per active contact, the normal
  // and tangential rows over u, and whether it is still in the system
  std::vector<Eigen::VectorXd> contact_jn, contact_jt;
  std::vector<char> contact_on;
  std::vector<double> contact_friction_normal;  // N, the normal force friction is scaled to
  int contact_count = 0;
};

}  // namespace squama
