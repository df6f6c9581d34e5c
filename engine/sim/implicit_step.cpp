#include "engine/sim/implicit_step.h"

#include <cmath>

#include "engine/sim/body_contact.h"
#include "engine/sim/force_elements.h"
#include "engine/sim/implicit_friction.h"
#include "engine/sim/sim_model.h"
#include "engine/sim/sim_model_impl.h"
#include "engine/util/check.h"

namespace squama {

using SimTK::Stage;

void implicit_step(const SimModel& model, SimState& s) {
  const SimModelImpl& m = model.impl();
  SimTK::State& st = s.state;
  const double h = model.project().sim.time_step;
  const int nj = model.joint_count();
  const int n = m.nu;
  // 1. Servo setpoints slew toward their targets (the value at the step's end).
  {
    SimTK::Vector& servo = m.servo->upd_servo_state(st);
    for (int j = 0; j < nj; ++j) servo[j] = slew(servo[j], s.targets[j], model.servo(j).max_speed, h);
  }
  // 2. Every force (friction, servo, gravity) at (q, u).
  generalized_force(model, s, s.rhs);
  s.force_record = s.rhs;
  const SimTK::Vector& u0 = st.getU();
  // 3. Implicit servo terms: with tau(q + h u+, u+) linearized,
  //    (M + h (d + h k) P) du = h (M udot - h k u)  on the joint coordinates.
  Eigen::MatrixXd& A = s.A;
  mass_matrix(model, s, A);
  s.mass_record = A;
  add_implicit_servo(model, h, s);
  for (int j = 0; j < nj; ++j) s.rhs[m.joint_u[j]] -= h * s.stiffness[j] * u0[m.joint_u[j]];
  if (!model.contact_mode()) add_implicit_friction(model, h, s);
  add_implicit_body_contact(model, h, s);
  s.lu.compute(A);
  s.du.noalias() = s.lu.solve(s.rhs);
  settle_body_contacts(model, h, s);
  // 4. Semi-implicit Euler: u+ = u + h du, q+ = q + h N(q) u+ (N = I for
  // Planar and Pin; contact mode's Free roots map angular velocity to
  // quaternion rates, normalized after the update).
  SimTK::Vector& u = st.updU();
  for (int i = 0; i < n; ++i) u[i] += h * s.du[i];
  if (model.contact_mode()) {
    m.matter.multiplyByN(st, false, st.getU(), s.qdot);
    SimTK::Vector& q = st.updQ();
    for (int i = 0; i < q.size(); ++i) q[i] += h * s.qdot[i];
    m.matter.normalizeQuaternions(st);
  } else {
    SimTK::Vector& q = st.updQ();
    for (int i = 0; i < n; ++i) q[i] += h * u[i];
  }
  const SimTK::Vector& q = st.getQ();
  // 5. Integral of the tracking error (frozen while saturated: anti-windup).
  {
    SimTK::Vector& servo = m.servo->upd_servo_state(st);
    for (int j = 0; j < nj; ++j) {
      const ServoParams& sp = model.servo(j);
      if (sp.ki <= 0.0) continue;
      double e = servo[j] - q[m.joint_q[j]];
      double pid = sp.kp * e + sp.ki * servo[nj + j];
      if (std::abs(pid) < sp.torque_limit) servo[nj + j] += h * e;
    }
  }
  st.setTime(st.getTime() + h);
  ++s.steps;
}

void generalized_force(const SimModel& model, SimState& s, Eigen::VectorXd& f) {
  const SimModelImpl& m = model.impl();
  SimTK::State& st = s.state;
  m.system.realize(st, Stage::Dynamics);
  m.matter.calcResidualForceIgnoringConstraints(st, m.system.getMobilityForces(st, Stage::Dynamics),
                                                m.system.getRigidBodyForces(st, Stage::Dynamics), s.zero_udot,
                                                s.residual);
  for (int r = 0; r < m.nu; ++r) f[r] = -s.residual[r];
}

void mass_matrix(const SimModel& model, SimState& s, Eigen::MatrixXd& M) {
  const SimModelImpl& m = model.impl();
  if (model.contact_mode()) {
    m.matter.calcM(s.state, s.M);
    SQUAMA_ASSERT(s.M.hasContiguousData(), "mass matrix storage");
    M = Eigen::Map<const Eigen::MatrixXd>(s.M.getContiguousScalarData(), m.nu, m.nu);
  } else {
    update_planar_kinematics(model, s);
    planar_mass_matrix(s.inertia, s.origin, s.joint_world, s.joint_u, M, s.columns);
  }
}

void add_implicit_servo(const SimModel& model, double c, SimState& s) {
  const SimModelImpl& m = model.impl();
  for (int j = 0; j < model.joint_count(); ++j) {
    ServoTorque t = m.servo->torque(s.state, j);
    const int k = m.joint_u[j];
    s.A(k, k) += c * (t.implicit_d + c * t.implicit_k);
    s.stiffness[j] = t.implicit_k;
  }
}

void update_planar_kinematics(const SimModel& model, SimState& s) {
  const SimModelImpl& m = model.impl();
  const SimTK::State& st = s.state;
  const Project& p = model.project();
  for (int i = 0; i < model.body_count(); ++i) {
    const SimTK::Vec3& o = m.matter.getMobilizedBody(m.link_body[i]).getBodyOriginLocation(st);
    s.origin[i] = {o[0], o[1]};
  }
  for (int j = 0; j < model.joint_count(); ++j) {
    const SimTK::Transform& Xc = m.matter.getMobilizedBody(m.link_body[p.joints[j].child]).getBodyTransform(st);
    SimTK::Vec3 a = Xc * SimTK::Vec3(p.joints[j].child_anchor.x, p.joints[j].child_anchor.y, p.joints[j].child_anchor_z);
    s.joint_world[j] = {a[0], a[1]};
  }
}

}  // namespace squama
