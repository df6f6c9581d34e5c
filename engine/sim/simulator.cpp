#include "engine/sim/simulator.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <fmt/format.h>

#include <algorithm>

#include "engine/friction/friction_jacobian.h"
#include "engine/sim/force_elements.h"
#include "engine/sim/planar_mass_matrix.h"
#include "engine/util/check.h"

namespace squama {

using SimTK::Stage;

struct Simulator::State {
  SimTK::State state;
  SimTK::Matrix M;          // mass matrix (work space)
  SimTK::Vector qdot;       // contact mode: N(q) u (work space)
  SimTK::Vector zero_udot, residual;  // inverse dynamics (work space)
  Eigen::MatrixXd A;        // M + h * implicit servo and friction terms
  Eigen::VectorXd rhs, du;
  Eigen::MatrixXd Jc;       // 2 x n contact point Jacobian (work space)
  std::vector<int> columns; // its non-zero columns
  std::vector<Vec2> origin;  // per link origin (work space)
  std::vector<PlanarLinkInertia> inertia;  // planar mass matrix inputs
  std::vector<int> joint_u;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  std::vector<Vec2> joint_world;  // joint axis locations (work space)
};

Simulator::Simulator(const SimModel& model) : model_(&model), s_(std::make_unique<State>()) {
  const SimModelImpl& m = model.impl();
  s_->state = m.system.getDefaultState();
  s_->A.resize(m.nu, m.nu);
  s_->rhs.resize(m.nu);
  s_->du.resize(m.nu);
  s_->Jc.resize(2, m.nu);
  s_->zero_udot.resize(m.nu);
  s_->zero_udot = 0.0;
  s_->residual.resize(m.nu);
  s_->columns.reserve(m.nu);
  s_->origin.resize(model.link_count());
  for (int i = 0; i < model.link_count(); ++i) {
    const Link& l = model.project().links[i];
    int root = model.topology().roots[model.topology().body_of_link[i]];
    s_->inertia.push_back({l.mass, l.mass * (l.length * l.length + l.width * l.width) / 12.0,
                           m.root_u[i], root, m.joints_to_root[i]});
  }
  for (SimTK::UIndex k : m.joint_u) s_->joint_u.push_back(k);
  s_->lu = Eigen::PartialPivLU<Eigen::MatrixXd>(m.nu);
  s_->joint_world.resize(model.joint_count());
  reset(model.project().design.orientation);
}

Simulator::~Simulator() = default;

double Simulator::time() const { return s_->state.getTime(); }

void Simulator::reset(const std::vector<double>& orientation) {
  const SimModelImpl& m = model_->impl();
  const Project& p = model_->project();
  const Topology& topo = model_->topology();
  if (static_cast<int>(orientation.size()) != model_->link_count())
    throw UserError(fmt::format("{}: a design needs one orientation per link ({}), got {}", p.source_file,
                                model_->link_count(), orientation.size()));
  for (size_t i = 0; i < orientation.size(); ++i)
    if (!std::isfinite(orientation[i]))
      throw UserError(fmt::format("{}: orientation of link '{}' is not finite ({})", p.source_file, p.links[i].name,
                                  orientation[i]));
  orientation_ = orientation;
  // A fresh state: no cache entry, discrete variable or time of the last run
  // is carried over (the orientation is set before anything is realized).
  s_->state = m.system.getDefaultState();
  SimTK::State& st = s_->state;
  m.friction->set_orientations(st, orientation_);
  st.setTime(0.0);
  std::vector<LinkPose> pose = rest_poses(p, topo);
  SimTK::Vector& q = st.updQ();
  st.updU() = 0.0;
  for (int j = 0; j < model_->joint_count(); ++j) q[m.joint_q[j]] = p.joints[j].rest_angle;
  for (int body = 0; body < topo.body_count(); ++body) {
    int root = topo.roots[body];
    const SimTK::MobilizedBody& b = m.matter.getMobilizedBody(m.link_body[root]);
    // Contact mode: resting on the ground at the static sinkage.
    double z = model_->contact_mode() ? 0.5 * p.links[root].height - p.sim.contact_sinkage : 0.0;
    b.setQToFitTransform(st, SimTK::Transform(SimTK::Rotation(pose[root].theta, SimTK::ZAxis),
                                              SimTK::Vec3(pose[root].x, pose[root].y, z)));
    // Rigid-body motion given for the reference link.
    const BodyInitial& init = initial_for_body(p, topo, body);
    int ref = init.link_index >= 0 ? init.link_index : root;
    Vec2 r{pose[root].x - pose[ref].x, pose[root].y - pose[ref].y};
    double w = init.angular_velocity;
    b.setUToFitVelocity(st, SimTK::SpatialVec(SimTK::Vec3(0, 0, w),
                                              SimTK::Vec3(init.velocity.x - w * r.y, init.velocity.y + w * r.x, 0)));
  }
  targets_.assign(model_->joint_count(), 0.0);
  SimTK::Vector& servo = m.servo->upd_servo_state(st);
  for (int j = 0; j < model_->joint_count(); ++j) {
    targets_[j] = p.joints[j].rest_angle;
    servo[j] = targets_[j];
    servo[model_->joint_count() + j] = 0.0;
  }
  steps_ = 0;
}

void Simulator::set_targets(const std::vector<double>& targets) {
  SQUAMA_ASSERT(targets.size() == targets_.size(), "one target per joint");
  for (size_t j = 0; j < targets.size(); ++j) {
    if (!std::isfinite(targets[j]))
      throw UserError(fmt::format("servo target for joint '{}' is not finite ({})",
                                  model_->project().joints[j].name, targets[j]));
    const ServoParams& sp = model_->servo(static_cast<int>(j));
    targets_[j] = std::clamp(targets[j], sp.lower, sp.upper);
  }
}

void Simulator::step() {
  SimModel::Exclusive exclusive(*model_);
  const SimModelImpl& m = model_->impl();
  SimTK::State& st = s_->state;
  const double h = model_->project().sim.time_step;
  const int nj = model_->joint_count();
  const int n = m.nu;
  // 1. Servo setpoints slew toward their targets (the value at the step's end).
  {
    SimTK::Vector& servo = m.servo->upd_servo_state(st);
    for (int j = 0; j < nj; ++j)
      servo[j] = slew(servo[j], targets_[j], model_->servo(j).max_speed, h);
  }
  // 2. Every force (friction, servo, gravity) at (q, u). M udot is the
  //    generalized applied force minus the inertial (Coriolis) force, which
  //    inverse dynamics with udot = 0 returns (negated) in O(n) -- cheaper
  //    than realizing accelerations.
  m.system.realize(st, Stage::Dynamics);
  const SimTK::Vector& u0 = st.getU();
  m.matter.calcResidualForceIgnoringConstraints(st, m.system.getMobilityForces(st, Stage::Dynamics),
                                                m.system.getRigidBodyForces(st, Stage::Dynamics),
                                                s_->zero_udot, s_->residual);
  // 3. Implicit servo terms: with tau(q + h u+, u+) linearized,
  //    (M + h (d + h k) P) du = h (M udot - h k u)  on the joint coordinates.
  Eigen::MatrixXd& A = s_->A;
  Eigen::VectorXd& rhs = s_->rhs;
  if (model_->contact_mode()) {
    m.matter.calcM(st, s_->M);
    SQUAMA_ASSERT(s_->M.hasContiguousData(), "mass matrix storage");
    A = Eigen::Map<const Eigen::MatrixXd>(s_->M.getContiguousScalarData(), n, n);
  } else {
    update_planar_kinematics();
    planar_mass_matrix(s_->inertia, s_->origin, s_->joint_world, s_->joint_u, A, s_->columns);
  }
  for (int r = 0; r < n; ++r) rhs[r] = -s_->residual[r];
  for (int j = 0; j < nj; ++j) {
    ServoTorque t = m.servo->torque(st, j);
    int k = m.joint_u[j];
    A(k, k) += h * (t.implicit_d + h * t.implicit_k);
    rhs[k] -= h * t.implicit_k * u0[k];
  }
  if (!model_->contact_mode()) add_implicit_friction(h);
  s_->lu.compute(A);
  s_->du.noalias() = s_->lu.solve(rhs);
  // 4. Semi-implicit Euler: u+ = u + h du, q+ = q + h N(q) u+ (N = I for
  // Planar and Pin; contact mode's Free roots map angular velocity to
  // quaternion rates, normalized after the update).
  SimTK::Vector& u = st.updU();
  for (int i = 0; i < n; ++i) u[i] += h * s_->du[i];
  if (model_->contact_mode()) {
    m.matter.multiplyByN(st, false, st.getU(), s_->qdot);
    SimTK::Vector& q = st.updQ();
    for (int i = 0; i < q.size(); ++i) q[i] += h * s_->qdot[i];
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
      const ServoParams& sp = model_->servo(j);
      if (sp.ki <= 0.0) continue;
      double e = servo[j] - q[m.joint_q[j]];
      double pid = sp.kp * e + sp.ki * servo[nj + j];
      if (std::abs(pid) < sp.torque_limit) servo[nj + j] += h * e;
    }
  }
  st.setTime(st.getTime() + h);
  ++steps_;
  check_finite();
}

void Simulator::update_planar_kinematics() {
  const SimModelImpl& m = model_->impl();
  const SimTK::State& st = s_->state;
  const Project& p = model_->project();
  for (int i = 0; i < model_->link_count(); ++i) {
    const SimTK::Vec3& o = m.matter.getMobilizedBody(m.link_body[i]).getBodyOriginLocation(st);
    s_->origin[i] = {o[0], o[1]};
  }
  for (int j = 0; j < model_->joint_count(); ++j) {
    const SimTK::Transform& Xc = m.matter.getMobilizedBody(m.link_body[p.joints[j].child]).getBodyTransform(st);
    SimTK::Vec3 a = Xc * SimTK::Vec3(p.joints[j].child_anchor.x, p.joints[j].child_anchor.y, 0);
    s_->joint_world[j] = {a[0], a[1]};
  }
}

void Simulator::mass_matrices(Eigen::MatrixXd& simbody, Eigen::MatrixXd& planar) {
  const SimModelImpl& m = model_->impl();
  m.system.realize(s_->state, Stage::Position);
  m.matter.calcM(s_->state, s_->M);
  simbody = Eigen::Map<const Eigen::MatrixXd>(s_->M.getContiguousScalarData(), m.nu, m.nu);
  planar.resize(m.nu, m.nu);
  if (model_->contact_mode()) {
    planar = simbody;
    return;
  }
  update_planar_kinematics();
  planar_mass_matrix(s_->inertia, s_->origin, s_->joint_world, s_->joint_u, planar, s_->columns);
}

void Simulator::add_implicit_friction(double h) {
  // A -= h * Jc^T (df/dv) Jc for every contact, Jc the point's 2 x n velocity
  // Jacobian: the root's (omega, vx, vy) columns and one column per joint on the
  // path to the root (rotation about the joint's axis).
  const SimModelImpl& m = model_->impl();
  const SimTK::State& st = s_->state;
  // Contact positions, velocities and supports as the friction element just
  // computed them; link origins and joint axes from update_planar_kinematics().
  const std::vector<ContactSample>& samples = m.friction->samples(st);
  const std::vector<Vec2>& origin = s_->origin;
  Eigen::MatrixXd& A = s_->A;
  Eigen::MatrixXd& Jc = s_->Jc;
  const double eps = model_->friction_law().eps;
  for (size_t ci = 0; ci < samples.size(); ++ci) {
    const ContactPoint& c = model_->contacts()[ci];
    const ContactSample& cs = samples[ci];
    const Vec2 pw = cs.point;
    Mat2 D = speed_regularization_jacobian(cs.velocity, cs.unit_force, cs.fn, eps);
    // Only the root's three columns and the path's joints are non-zero.
    std::vector<int>& cols = s_->columns;
    cols.clear();
    int ru = m.root_u[c.link];
    int root = model_->topology().roots[model_->topology().body_of_link[c.link]];
    const Vec2 o = origin[root];
    Jc(0, ru) = -(pw.y - o.y);
    Jc(1, ru) = pw.x - o.x;
    Jc(0, ru + 1) = 1.0;
    Jc(1, ru + 1) = 0.0;
    Jc(0, ru + 2) = 0.0;
    Jc(1, ru + 2) = 1.0;
    cols.insert(cols.end(), {ru, ru + 1, ru + 2});
    for (int j : m.joints_to_root[c.link]) {
      int k = m.joint_u[j];
      Jc(0, k) = -(pw.y - s_->joint_world[j].y);
      Jc(1, k) = pw.x - s_->joint_world[j].x;
      cols.push_back(k);
    }
    // A -= h Jc^T D Jc over the non-zero columns.
    for (int a : cols) {
      const double ax = D.xx * Jc(0, a) + D.xy * Jc(1, a);  // (D Jc)(:, a)
      const double ay = D.yx * Jc(0, a) + D.yy * Jc(1, a);
      for (int b : cols) A(b, a) -= h * (Jc(0, b) * ax + Jc(1, b) * ay);
    }
  }
}

void Simulator::check_finite() const {
  const SimTK::State& st = s_->state;
  const SimTK::Vector& u = st.getU();
  const SimTK::Vector& q = st.getQ();
  const double vmax = model_->project().sim.max_speed;
  bool finite = true, fast = false;
  for (int i = 0; i < u.size(); ++i) {
    finite = finite && std::isfinite(u[i]) && std::isfinite(q[i]);
    fast = fast || std::abs(u[i]) > vmax;  // cheap trigger for the exact per-link check
  }
  if (!finite) {
    // Name the first link whose mobilizer coordinates went bad.
    const SimModelImpl& m = model_->impl();
    std::string link = "?";
    for (int i = 0; i < model_->link_count() && link == "?"; ++i) {
      const SimTK::MobilizedBody& b = m.matter.getMobilizedBody(m.link_body[i]);
      for (int k = 0; k < b.getNumU(st); ++k)
        if (!std::isfinite(u[b.getFirstUIndex(st) + k])) link = model_->project().links[i].name;
      for (int k = 0; k < b.getNumQ(st); ++k)
        if (!std::isfinite(q[b.getFirstQIndex(st) + k])) link = model_->project().links[i].name;
    }
    throw SimulationDiverged(fmt::format(
        "{}: simulation diverged at t = {:.4f} s: the state of link '{}' became non-finite "
        "(NaN/inf); try a smaller simulation.time_step or softer servo gains",
        model_->project().source_file, st.getTime(), link));
  }
  if (!fast) return;
  std::vector<Vec2> lin;
  std::vector<double> ang;
  link_velocities(lin, ang);
  for (size_t i = 0; i < lin.size(); ++i) {
    double speed = norm(lin[i]) + std::abs(ang[i]) * 0.5 * model_->project().links[i].length;
    if (speed > vmax)
      throw SimulationDiverged(fmt::format(
          "{}: simulation diverged at t = {:.4f} s: link '{}' reached {:.3g} m/s "
          "(simulation.max_speed = {} m/s); try a smaller simulation.time_step or softer servo gains",
          model_->project().source_file, st.getTime(), model_->project().links[i].name, speed, vmax));
  }
}

void Simulator::link_poses(std::vector<LinkPose>& out) const {
  const SimModelImpl& m = model_->impl();
  m.system.realize(s_->state, Stage::Position);
  out.resize(model_->link_count());
  for (int i = 0; i < model_->link_count(); ++i) {
    const SimTK::Transform& X = m.matter.getMobilizedBody(m.link_body[i]).getBodyTransform(s_->state);
    out[i] = {X.p()[0], X.p()[1], std::atan2(X.R().x()[1], X.R().x()[0])};
  }
}

void Simulator::link_heights(std::vector<double>& out) const {
  const SimModelImpl& m = model_->impl();
  m.system.realize(s_->state, Stage::Position);
  out.resize(model_->link_count());
  for (int i = 0; i < model_->link_count(); ++i)
    out[i] = m.matter.getMobilizedBody(m.link_body[i]).getBodyTransform(s_->state).p()[2];
}

void Simulator::link_transforms(std::vector<LinkPose3>& out) const {
  const SimModelImpl& m = model_->impl();
  m.system.realize(s_->state, Stage::Position);
  out.resize(model_->link_count());
  for (int i = 0; i < model_->link_count(); ++i) {
    const SimTK::Transform& X = m.matter.getMobilizedBody(m.link_body[i]).getBodyTransform(s_->state);
    for (int r = 0; r < 3; ++r) {
      out[i].p[r] = X.p()[r];
      for (int c = 0; c < 3; ++c) out[i].R[3 * r + c] = X.R()[r][c];
    }
  }
}

void Simulator::link_velocities(std::vector<Vec2>& linear, std::vector<double>& angular) const {
  const SimModelImpl& m = model_->impl();
  m.system.realize(s_->state, Stage::Velocity);
  linear.resize(model_->link_count());
  angular.resize(model_->link_count());
  for (int i = 0; i < model_->link_count(); ++i) {
    const SimTK::SpatialVec& V = m.matter.getMobilizedBody(m.link_body[i]).getBodyVelocity(s_->state);
    linear[i] = {V[1][0], V[1][1]};
    angular[i] = V[0][2];
  }
}

void Simulator::joint_angles(std::vector<double>& out) const {
  out.resize(model_->joint_count());
  for (int j = 0; j < model_->joint_count(); ++j) out[j] = s_->state.getQ()[model_->impl().joint_q[j]];
}

void Simulator::joint_rates(std::vector<double>& out) const {
  out.resize(model_->joint_count());
  for (int j = 0; j < model_->joint_count(); ++j) out[j] = s_->state.getU()[model_->impl().joint_u[j]];
}

Vec2 Simulator::center_of_mass() const {
  std::vector<LinkPose> pose;
  link_poses(pose);
  Vec2 c;
  double mass = 0.0;
  for (int i = 0; i < model_->link_count(); ++i) {
    double mi = model_->project().links[i].mass;
    c = c + mi * Vec2{pose[i].x, pose[i].y};
    mass += mi;
  }
  return (1.0 / mass) * c;
}

double Simulator::kinetic_energy() const {
  const SimModelImpl& m = model_->impl();
  m.system.realize(s_->state, Stage::Velocity);
  return m.matter.calcKineticEnergy(s_->state);
}

void Simulator::contact_forces(std::vector<Vec2>& out) const {
  const SimModelImpl& m = model_->impl();
  m.system.realize(s_->state, Stage::Velocity);
  m.friction->contact_forces(s_->state, out);
}

}  // namespace squama
