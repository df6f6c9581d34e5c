#include "engine/sim/simulator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/sim/force_elements.h"
#include "engine/sim/implicit_step.h"
#include "engine/sim/initial_state.h"
#include "engine/sim/kernel/kernel_reset.h"
#include "engine/sim/kernel/kernel_step.h"
#include "engine/sim/link_kinematics.h"
#include "engine/sim/rosenbrock_step.h"
#include "engine/sim/sim_model_impl.h"
#include "engine/sim/sim_state.h"
#include "engine/util/check.h"

namespace squama {

namespace {

// Kernel observations want its kinematics at the current (q, u).
kernel::State& realized(const SimModel& model, kernel::State& k) {
  if (!k.kinematics_valid) kernel::update_kinematics(*model.kernel(), k);
  return k;
}

double heading(const Pose2& x) { return std::atan2(x.s, x.c); }

}  // namespace

Simulator::Simulator(const SimModel& model) : model_(&model) {
  if (model.kernel()) {
    k_ = std::make_unique<kernel::State>();
    kernel::prepare_state(*model.kernel(), *k_);
  } else {
    s_ = std::make_unique<SimState>();
    allocate_workspace(model, *s_);
  }
  reset(model.project().design.orientation);
}

Simulator::~Simulator() = default;

double Simulator::time() const { return k_ ? k_->time : s_->state.getTime(); }
long Simulator::steps_taken() const { return k_ ? k_->steps : s_->steps; }

const std::vector<double>& Simulator::orientation() const { return orientation_; }

const std::vector<double>& Simulator::targets() const {
  if (k_) targets_.assign(k_->targets.begin(), k_->targets.begin() + model_->joint_count());
  return k_ ? targets_ : s_->targets;
}

void Simulator::reset(const std::vector<double>& orientation) {
  if (!k_) {
    set_initial_state(*model_, orientation, *s_);
    orientation_ = s_->orientation;
    return;
  }
  check_design(*model_, orientation);
  orientation_ = orientation;
  kernel::reset(*model_->kernel(), model_->project(), model_->topology(), orientation, *k_);
}

void Simulator::place_object(int k, Vec2 position, double heading) {
  SQUAMA_ASSERT(k >= 0 && k < model_->object_count(), "an object index");
  if (k_)
    kernel::place_object(*model_->kernel(), k, position, heading, *k_);
  else
    squama::place_object(*model_, k, position, heading, *s_);
}

void Simulator::set_targets(const std::vector<double>& targets) {
  SQUAMA_ASSERT(static_cast<int>(targets.size()) == model_->joint_count(), "one target per joint");
  for (size_t j = 0; j < targets.size(); ++j) {
    if (!std::isfinite(targets[j]))
      throw UserError(fmt::format("servo target for joint '{}' is not finite ({})",
                                  model_->project().joints[j].name, targets[j]));
    const ServoParams& sp = model_->servo(static_cast<int>(j));
    (k_ ? k_->targets[j] : s_->targets[j]) = std::clamp(targets[j], sp.lower, sp.upper);
  }
}

void Simulator::step() {
  if (k_) {
    kernel::step(*model_->kernel(), *k_);
    check_diverged(*model_, *k_);
    return;
  }
  SimModel::Exclusive exclusive(*model_);
  if (model_->project().sim.integrator == Integrator::rosenbrock2)
    rosenbrock2_step(*model_, *s_);
  else
    implicit_step(*model_, *s_);
  check_diverged(*model_, s_->state);
}

void Simulator::mass_matrices(Eigen::MatrixXd& simbody, Eigen::MatrixXd& planar) {
  SQUAMA_ASSERT(s_ != nullptr, "mass_matrices: a Simbody simulator");
  const SimModelImpl& m = model_->impl();
  m.system.realize(s_->state, SimTK::Stage::Position);
  m.matter.calcM(s_->state, s_->M);
  simbody = Eigen::Map<const Eigen::MatrixXd>(s_->M.getContiguousScalarData(), m.nu, m.nu);
  planar.resize(m.nu, m.nu);
  if (model_->contact_mode()) {
    planar = simbody;
    return;
  }
  update_planar_kinematics(*model_, *s_);
  planar_mass_matrix(s_->inertia, s_->origin, s_->joint_world, s_->joint_u, planar, s_->columns);
}

SimSnapshot Simulator::snapshot() const {
  SimSnapshot out;
  const int nj = model_->joint_count();
  if (k_) {
    const int n = model_->kernel()->nu;
    out.time = k_->time;
    out.q.assign(k_->q.begin(), k_->q.begin() + n);
    out.u.assign(k_->u.begin(), k_->u.begin() + n);
    out.setpoint.assign(k_->setpoint.begin(), k_->setpoint.begin() + nj);
    out.integral.assign(k_->integral.begin(), k_->integral.begin() + nj);
    out.targets.assign(k_->targets.begin(), k_->targets.begin() + nj);
    return out;
  }
  const SimTK::State& st = s_->state;
  out.time = st.getTime();
  for (int i = 0; i < st.getNQ(); ++i) out.q.push_back(st.getQ()[i]);
  for (int i = 0; i < st.getNU(); ++i) out.u.push_back(st.getU()[i]);
  const SimTK::Vector& servo = model_->impl().servo->servo_state(st);
  for (int j = 0; j < nj; ++j) {
    out.setpoint.push_back(servo[j]);
    out.integral.push_back(servo[nj + j]);
  }
  out.targets = s_->targets;
  return out;
}

void Simulator::restore(const SimSnapshot& in) {
  const int nj = model_->joint_count();
  SQUAMA_ASSERT(static_cast<int>(in.setpoint.size()) == nj && static_cast<int>(in.integral.size()) == nj &&
                    static_cast<int>(in.targets.size()) == nj,
                "a snapshot of this model");
  if (k_) {
    SQUAMA_ASSERT(static_cast<int>(in.q.size()) == model_->kernel()->nu && in.u.size() == in.q.size(),
                  "a snapshot of this model");
    std::copy(in.q.begin(), in.q.end(), k_->q.begin());
    std::copy(in.u.begin(), in.u.end(), k_->u.begin());
    std::copy(in.setpoint.begin(), in.setpoint.end(), k_->setpoint.begin());
    std::copy(in.integral.begin(), in.integral.end(), k_->integral.begin());
    std::copy(in.targets.begin(), in.targets.end(), k_->targets.begin());
    k_->time = in.time;
    k_->kinematics_valid = false;
    return;
  }
  SimTK::State& st = s_->state;
  SQUAMA_ASSERT(static_cast<int>(in.q.size()) == st.getNQ() && static_cast<int>(in.u.size()) == st.getNU(),
                "a snapshot of this model");
  for (int i = 0; i < st.getNQ(); ++i) st.updQ()[i] = in.q[i];
  for (int i = 0; i < st.getNU(); ++i) st.updU()[i] = in.u[i];
  SimTK::Vector& servo = model_->impl().servo->upd_servo_state(st);
  for (int j = 0; j < nj; ++j) {
    servo[j] = in.setpoint[j];
    servo[nj + j] = in.integral[j];
  }
  s_->targets = in.targets;
  st.setTime(in.time);
}

void Simulator::record_step_terms(bool on) {
  if (k_) k_->record_terms = on;
}

StepTerms Simulator::last_step_terms() const {
  StepTerms t;
  if (k_) {
    const int n = model_->kernel()->nu;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    t.mass = Eigen::Map<const RowMajor>(k_->mass.data(), n, n);
    t.system = Eigen::Map<const RowMajor>(k_->system.data(), n, n);
    t.force = Eigen::Map<const Eigen::VectorXd>(k_->f.data(), n);
    t.rhs = Eigen::Map<const Eigen::VectorXd>(k_->rhs.data(), n);
    t.du = Eigen::Map<const Eigen::VectorXd>(k_->du.data(), n);
    return t;
  }
  t.mass = s_->mass_record;
  t.system = s_->A;
  t.force = s_->force_record;
  t.rhs = s_->rhs;
  t.du = s_->du;
  return t;
}

void Simulator::link_poses(std::vector<LinkPose>& out) const {
  if (!k_) return squama::link_poses(*model_, s_->state, out);
  const kernel::State& k = realized(*model_, *k_);
  out.resize(model_->link_count());
  for (int i = 0; i < model_->link_count(); ++i) out[i] = {k.pose[i].p.x, k.pose[i].p.y, heading(k.pose[i])};
}

void Simulator::link_heights(std::vector<double>& out) const {
  if (!k_) return squama::link_heights(*model_, s_->state, out);
  out.assign(model_->link_count(), 0.0);  // planar mode: every link on the ground
}

void Simulator::link_transforms(std::vector<LinkPose3>& out) const {
  if (!k_) return squama::link_transforms(*model_, s_->state, out);
  const kernel::State& k = realized(*model_, *k_);
  out.resize(model_->link_count());
  for (int i = 0; i < model_->link_count(); ++i) {
    const Pose2& x = k.pose[i];
    out[i].p = {x.p.x, x.p.y, 0.0};
    out[i].R = {x.c, -x.s, 0.0, x.s, x.c, 0.0, 0.0, 0.0, 1.0};
  }
}

void Simulator::link_velocities(std::vector<Vec2>& linear, std::vector<double>& angular) const {
  if (!k_) return squama::link_velocities(*model_, s_->state, linear, angular);
  const kernel::State& k = realized(*model_, *k_);
  linear.assign(k.velocity.begin(), k.velocity.begin() + model_->link_count());
  angular.assign(k.omega.begin(), k.omega.begin() + model_->link_count());
}

Vec2 Simulator::center_of_mass() const {
  if (!k_) return squama::center_of_mass(*model_, s_->state);
  const kernel::State& k = realized(*model_, *k_);
  Vec2 c;
  double mass = 0.0;
  for (int i = 0; i < model_->link_count(); ++i) {
    const double mi = model_->project().links[i].mass;
    c = c + mi * k.pose[i].p;
    mass += mi;
  }
  return (1.0 / mass) * c;
}

double Simulator::kinetic_energy() const {
  if (!k_) return squama::kinetic_energy(*model_, s_->state);
  return kernel::kinetic_energy(*model_->kernel(), *k_);
}

void Simulator::contact_forces(std::vector<Vec2>& out) const {
  if (!k_) return squama::contact_forces(*model_, s_->state, out);
  kernel::ground_forces(*model_->kernel(), *k_);
  out.resize(model_->contacts().size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = k_->ground[i].force;
}

void Simulator::contact_forces_3d(std::vector<ContactForce3>& out) const {
  if (!k_) return squama::contact_forces_3d(*model_, s_->state, out);
  kernel::ground_forces(*model_->kernel(), *k_);
  out.resize(model_->contacts().size());
  for (size_t i = 0; i < out.size(); ++i) {
    const kernel::GroundSample& g = k_->ground[i];
    out[i] = {{g.point.x, g.point.y, 0.0}, {g.force.x, g.force.y, 0.0}};
  }
}

void Simulator::object_poses(std::vector<LinkPose>& out) const {
  if (!k_) return squama::object_poses(*model_, s_->state, out);
  const kernel::State& k = realized(*model_, *k_);
  out.clear();
  for (int j = 0; j < model_->object_count(); ++j) {
    const Pose2& x = k.pose[model_->link_count() + j];
    const double theta = heading(x);
    const Vec2 frame = x.p - rotate(model_->object_mass_properties(j).com, theta);
    out.push_back({frame.x, frame.y, theta});
  }
}

void Simulator::body_contacts(std::vector<BodyContactForce>& out) const {
  if (!k_) return squama::body_contacts(*model_, s_->state, out);
  kernel::body_contact_forces(*model_->kernel(), *k_);
  out.clear();
  for (int i = 0; i < k_->contact_count; ++i) {
    const kernel::ContactSample& s = k_->contact[i];
    out.push_back({{s.a, s.b, s.point, s.normal, s.separation}, s.friction_normal, s.ft});
  }
}

void Simulator::joint_angles(std::vector<double>& out) const {
  out.resize(model_->joint_count());
  for (int j = 0; j < model_->joint_count(); ++j)
    out[j] = k_ ? k_->q[model_->kernel()->joint_u[j]] : s_->state.getQ()[model_->impl().joint_q[j]];
}

void Simulator::joint_rates(std::vector<double>& out) const {
  out.resize(model_->joint_count());
  for (int j = 0; j < model_->joint_count(); ++j)
    out[j] = k_ ? k_->u[model_->kernel()->joint_u[j]] : s_->state.getU()[model_->impl().joint_u[j]];
}

}  // namespace squama
