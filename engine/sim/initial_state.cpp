#include "engine/sim/initial_state.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/model/rest_pose.h"
#include "engine/sim/force_elements.h"
#include "engine/sim/sim_model.h"
#include "engine/sim/sim_model_impl.h"
#include "engine/util/check.h"
#include "engine/util/user_error.h"

namespace squama {

void allocate_workspace(const SimModel& model, SimState& s) {
  const SimModelImpl& m = model.impl();
  s.state = m.system.getDefaultState();
  s.A.resize(m.nu, m.nu);
  s.rhs.resize(m.nu);
  s.du.resize(m.nu);
  s.Jc.resize(2, m.nu);
  s.zero_udot.resize(m.nu);
  s.zero_udot = 0.0;
  s.residual.resize(m.nu);
  s.columns.reserve(m.nu);
  s.origin.resize(model.body_count());
  for (int i = 0; i < model.link_count(); ++i) {
    const Link& l = model.project().links[i];
    s.inertia.push_back({l.mass, l.mass * (l.length * l.length + l.width * l.width) / 12.0,
                         m.root_u[i], m.root_of[i], m.joints_to_root[i]});
  }
  for (int k = 0; k < model.object_count(); ++k) {
    const int i = model.link_count() + k;
    s.inertia.push_back({model.body_mass(i), model.object_mass_properties(k).inertia, m.root_u[i], i, {}});
  }
  for (SimTK::UIndex k : m.joint_u) s.joint_u.push_back(k);
  s.lu = Eigen::PartialPivLU<Eigen::MatrixXd>(m.nu);
  s.joint_world.resize(model.joint_count());
  s.stiffness.assign(model.joint_count(), 0.0);
  const int nq = s.state.getNQ();
  s.M0.resize(m.nu, m.nu);
  s.M1.resize(m.nu, m.nu);
  s.lu_mass = Eigen::PartialPivLU<Eigen::MatrixXd>(m.nu);
  for (Eigen::VectorXd* v : {&s.f1, &s.k1u, &s.k2u, &s.a1, &s.u0}) v->resize(m.nu);
  for (Eigen::VectorXd* v : {&s.q0, &s.k1q, &s.k2q, &s.qs}) v->resize(nq);
  s.setpoint0.assign(model.joint_count(), 0.0);
  s.integral0.assign(model.joint_count(), 0.0);
  s.k1i.assign(model.joint_count(), 0.0);
}

void check_design(const SimModel& model, const std::vector<double>& orientation) {
  const Project& p = model.project();
  if (static_cast<int>(orientation.size()) != model.link_count())
    throw UserError(fmt::format("{}: a design needs one orientation per link ({}), got {}", p.source_file,
                                model.link_count(), orientation.size()));
  for (size_t i = 0; i < orientation.size(); ++i)
    if (!std::isfinite(orientation[i]))
      throw UserError(fmt::format("{}: orientation of link '{}' is not finite ({})", p.source_file, p.links[i].name,
                                  orientation[i]));
}

void set_initial_state(const SimModel& model, const std::vector<double>& orientation, SimState& s) {
  const SimModelImpl& m = model.impl();
  const Project& p = model.project();
  const Topology& topo = model.topology();
  check_design(model, orientation);
  s.orientation = orientation;
  // A fresh state: no cache entry, discrete variable or time of the last run
  // is carried over (the orientation is set before anything is realized).
  s.state = m.system.getDefaultState();
  SimTK::State& st = s.state;
  m.friction->set_orientations(st, s.orientation);
  st.setTime(0.0);
  std::vector<LinkPose> pose = rest_poses(p, topo);
  SimTK::Vector& q = st.updQ();
  st.updU() = 0.0;
  for (int j = 0; j < model.joint_count(); ++j) q[m.joint_q[j]] = p.joints[j].rest_angle;
  for (int body = 0; body < topo.body_count(); ++body) {
    int root = topo.roots[body];
    const SimTK::MobilizedBody& b = m.matter.getMobilizedBody(m.link_body[root]);
    // Contact mode: resting on the ground at the static sinkage; on terrain,
    // tilted to its normal under the root and lifted to its height there.
    double z = model.contact_mode() ? root_height_above_ground(p, topo, body) - p.sim.contact_sinkage : 0.0;
    SimTK::Rotation R(pose[root].theta, SimTK::ZAxis);
    SimTK::Vec3 at(pose[root].x, pose[root].y, z);
    if (model.contact_mode() && !p.terrain.flat()) {
      const TerrainSample g = sample_terrain(p.terrain, pose[root].x, pose[root].y);
      double n[3];
      terrain_normal(g, n);
      const SimTK::Vec3 up(n[0], n[1], n[2]);
      // The same tilt as terrain_tilt() (engine/model/terrain.h), built by
      // Simbody: Rodrigues differs in the last bits, and that moves the
      // committed ski results (the shipped controller's return 2.1339 -> 2.1393).
      const SimTK::Vec3 axis = SimTK::Vec3(0, 0, 1) % up;
      if (axis.norm() > 1e-12)
        R = SimTK::Rotation(std::acos(std::clamp(n[2], -1.0, 1.0)), SimTK::UnitVec3(axis)) * R;
      at = SimTK::Vec3(pose[root].x, pose[root].y, g.height) + z * up;
    }
    b.setQToFitTransform(st, SimTK::Transform(R, at));
    // Rigid-body motion given for the reference link.
    const BodyInitial& init = initial_for_body(p, topo, body);
    int ref = init.link_index >= 0 ? init.link_index : root;
    Vec2 r{pose[root].x - pose[ref].x, pose[root].y - pose[ref].y};
    double w = init.angular_velocity;
    b.setUToFitVelocity(st, SimTK::SpatialVec(SimTK::Vec3(0, 0, w),
                                              SimTK::Vec3(init.velocity.x - w * r.y, init.velocity.y + w * r.x, 0)));
  }
  // Objects: the body frame sits at the centre of mass, `com` in the object's frame.
  for (int k = 0; k < model.object_count(); ++k) {
    const WorldObject& o = p.world.objects[k];
    const SimTK::MobilizedBody& b = m.matter.getMobilizedBody(m.link_body[model.link_count() + k]);
    const Vec2 r = rotate(model.object_mass_properties(k).com, o.heading);
    const Vec2 c = o.position + r;
    b.setQToFitTransform(st, SimTK::Transform(SimTK::Rotation(o.heading, SimTK::ZAxis), SimTK::Vec3(c.x, c.y, 0)));
    const double w = o.angular_velocity;
    b.setUToFitVelocity(st, SimTK::SpatialVec(SimTK::Vec3(0, 0, w),
                                              SimTK::Vec3(o.velocity.x - w * r.y, o.velocity.y + w * r.x, 0)));
  }
  s.targets.assign(model.joint_count(), 0.0);
  SimTK::Vector& servo = m.servo->upd_servo_state(st);
  for (int j = 0; j < model.joint_count(); ++j) {
    s.targets[j] = p.joints[j].rest_angle;
    servo[j] = s.targets[j];
    servo[model.joint_count() + j] = 0.0;
  }
  s.steps = 0;
}

void place_object(const SimModel& model, int k, Vec2 position, double heading, SimState& s) {
  SQUAMA_ASSERT(k >= 0 && k < model.object_count(), "an object index");
  const SimModelImpl& m = model.impl();
  const SimTK::MobilizedBody& b = m.matter.getMobilizedBody(m.link_body[model.link_count() + k]);
  const Vec2 c = position + rotate(model.object_mass_properties(k).com, heading);
  b.setQToFitTransform(s.state, SimTK::Transform(SimTK::Rotation(heading, SimTK::ZAxis), SimTK::Vec3(c.x, c.y, 0)));
  b.setUToFitVelocity(s.state, SimTK::SpatialVec(SimTK::Vec3(0, 0, 0), SimTK::Vec3(0, 0, 0)));
}

}  // namespace squama
