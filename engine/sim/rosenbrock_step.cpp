#include "engine/sim/rosenbrock_step.h"

#include <cmath>

#include "engine/sim/body_contact.h"
#include "engine/sim/force_elements.h"
#include "engine/sim/implicit_friction.h"
#include "engine/sim/implicit_step.h"
#include "engine/sim/sim_model.h"
#include "engine/sim/sim_model_impl.h"

namespace squama {

namespace {

// The servo integral's rate: the tracking error, frozen while the PID
// saturates (anti-windup, as implicit_step).
double integral_rate(const ServoParams& sp, double setpoint, double q, double integral) {
  if (sp.ki <= 0.0) return 0.0;
  const double e = setpoint - q;
  return std::abs(sp.kp * e + sp.ki * integral) < sp.torque_limit ? e : 0.0;
}

// qdot = N(q) u for the state's q (N = I in planar mode).
void q_rate(const SimModel& model, SimState& s, const Eigen::VectorXd& u, Eigen::VectorXd& qdot) {
  const int nu = model.impl().nu;
  if (!model.contact_mode()) {
    qdot = u;
    return;
  }
  SimTK::Vector in(nu), out;
  for (int i = 0; i < nu; ++i) in[i] = u[i];
  model.impl().matter.multiplyByN(s.state, false, in, out);
  for (int i = 0; i < out.size(); ++i) qdot[i] = out[i];
}

}  // namespace

// ROS2 on y = (q, u, servo integral), with J = [[0, N], [M^-1 K, M^-1 C]]
// (K = -k P, C = -d P + Jc^T D Jc; the integral's column is left out, as a
// W-method allows):
//   (I - gamma h J) k1 = h F(t, y)
//   (I - gamma h J) k2 = h F(t + h, y + k1) - 2 k1
//   y+ = y + 3/2 k1 + 1/2 k2,  gamma = 1 + 1/sqrt(2).
// Eliminating the q rows, each stage solves W k_u = M r_u + gamma h K r_q and
// sets k_q = r_q + gamma h N k_u. The servo setpoint slews over the step: the
// value at t in stage 1, at t + h in stage 2.
void rosenbrock2_step(const SimModel& model, SimState& s) {
  const SimModelImpl& m = model.impl();
  SimTK::State& st = s.state;
  const double h = model.project().sim.time_step;
  const double gamma = 1.0 + 1.0 / std::sqrt(2.0);
  const double gh = gamma * h;
  const int nj = model.joint_count();
  const int nu = m.nu;
  const int nq = st.getNQ();
  const double t0 = st.getTime();

  // Stage 1 at (t, y).
  {
    const SimTK::Vector& servo = m.servo->servo_state(st);
    for (int j = 0; j < nj; ++j) {
      s.setpoint0[j] = servo[j];
      s.integral0[j] = servo[nj + j];
    }
  }
  generalized_force(model, s, s.rhs);
  for (int i = 0; i < nq; ++i) s.q0[i] = st.getQ()[i];
  for (int i = 0; i < nu; ++i) s.u0[i] = st.getU()[i];
  mass_matrix(model, s, s.M0);
  s.A = s.M0;
  add_implicit_servo(model, gh, s);
  if (!model.contact_mode()) add_implicit_friction(model, gh, s);
  add_implicit_body_contact(model, gh, s);
  s.lu.compute(s.A);
  s.rhs *= h;
  for (int j = 0; j < nj; ++j) s.rhs[m.joint_u[j]] -= gh * h * s.stiffness[j] * s.u0[m.joint_u[j]];
  s.k1u.noalias() = s.lu.solve(s.rhs);
  s.du = s.u0 + gamma * s.k1u;
  q_rate(model, s, s.du, s.k1q);
  s.k1q *= h;
  for (int j = 0; j < nj; ++j)
    s.k1i[j] =
        h * integral_rate(model.servo(j), s.setpoint0[j], s.q0[m.joint_q[j]], s.integral0[j]);

  // Stage 2 at (t + h, y + k1).
  {
    SimTK::Vector& q = st.updQ();
    for (int i = 0; i < nq; ++i) q[i] = s.q0[i] + s.k1q[i];
    SimTK::Vector& u = st.updU();
    for (int i = 0; i < nu; ++i) u[i] = s.u0[i] + s.k1u[i];
    SimTK::Vector& servo = m.servo->upd_servo_state(st);
    for (int j = 0; j < nj; ++j) {
      servo[j] = slew(s.setpoint0[j], s.targets[j], model.servo(j).max_speed, h);
      servo[nj + j] = s.integral0[j] + s.k1i[j];
    }
    st.setTime(t0 + h);
  }
  generalized_force(model, s, s.f1);
  mass_matrix(model, s, s.M1);
  s.lu_mass.compute(s.M1);
  s.a1.noalias() = s.lu_mass.solve(s.f1);
  // r_q = h N1 u1 - 2 k1q; r_u = h a1 - 2 k1u
  for (int i = 0; i < nu; ++i) s.du[i] = st.getU()[i];
  q_rate(model, s, s.du, s.k2q);
  s.k2q = h * s.k2q - 2.0 * s.k1q;  // r_q, k2q's first term
  s.du = h * s.a1 - 2.0 * s.k1u;    // r_u
  s.rhs.noalias() = s.M0 * s.du;
  for (int j = 0; j < nj; ++j) s.rhs[m.joint_u[j]] -= gh * s.stiffness[j] * s.k2q[m.joint_q[j]];
  s.k2u.noalias() = s.lu.solve(s.rhs);
  // k2q = r_q + gamma h N k2u, N taken at the stage-2 state (in contact mode
  // an O(h^3) change per step; planar N = I).
  q_rate(model, s, s.k2u, s.qs);
  s.k2q += gh * s.qs;
  SimTK::Vector& servo = m.servo->upd_servo_state(st);
  for (int j = 0; j < nj; ++j) {
    const double rate =
        integral_rate(model.servo(j), servo[j], st.getQ()[m.joint_q[j]], servo[nj + j]);
    const double k2i = h * rate - 2.0 * s.k1i[j];
    servo[nj + j] = s.integral0[j] + 1.5 * s.k1i[j] + 0.5 * k2i;
  }
  // y+ = y + 3/2 k1 + 1/2 k2 (the setpoint stays at its value at t + h).
  SimTK::Vector& q = st.updQ();
  for (int i = 0; i < nq; ++i) q[i] = s.q0[i] + 1.5 * s.k1q[i] + 0.5 * s.k2q[i];
  SimTK::Vector& u = st.updU();
  for (int i = 0; i < nu; ++i) u[i] = s.u0[i] + 1.5 * s.k1u[i] + 0.5 * s.k2u[i];
  if (model.contact_mode()) m.matter.normalizeQuaternions(st);
  ++s.steps;
}

}  // namespace squama
