#include "engine/sim/sim_model.h"

#include <algorithm>
#include <cmath>

#include "engine/model/rest_pose.h"

#include "engine/sim/body_contact.h"
#include "engine/sim/force_elements.h"
#include "engine/sim/kernel/kernel_model.h"
#include "engine/sim/sim_model_impl.h"
#include "engine/util/check.h"
#include "engine/util/user_error.h"

namespace squama {

using namespace SimTK;

std::vector<ContactPoint> planar_contact_points(const Project& p) {
  std::vector<ContactPoint> out;
  const double a = 1.0 / (2.0 * std::sqrt(3.0));
  for (size_t i = 0; i < p.links.size(); ++i) {
    const Link& l = p.links[i];
    double fn = 0.5 * l.mass * p.sim.gravity;
    out.push_back({static_cast<int>(i), {a * l.length, 0.0}, 0.0, fn, 0.0, 0.0});
    out.push_back({static_cast<int>(i), {-a * l.length, 0.0}, 0.0, fn, 0.0, 0.0});
  }
  return out;
}

std::vector<ContactPoint> ground_contact_points(const Project& p, const Topology& topo) {
  // The links whose bottoms rest on the ground carry their body's whole
  // weight: a lifted link's (one hung above others on a hinge height) goes to
  // them in proportion to their mass, and sizes their stiffness for the same
  // static sinkage. A lifted link keeps its own-weight contacts: they press
  // only when it touches the ground (the ski robot's body after a fall).
  const std::vector<double> z = rest_heights(p, topo);
  std::vector<double> bottom(p.links.size()), lowest(topo.body_count(), 1e300);
  for (size_t i = 0; i < p.links.size(); ++i) {
    bottom[i] = z[i] - 0.5 * p.links[i].height;
    double& low = lowest[topo.body_of_link[i]];
    low = std::min(low, bottom[i]);
  }
  auto on_ground = [&](size_t i) { return bottom[i] <= lowest[topo.body_of_link[i]] + 1e-9; };
  std::vector<double> ground_mass(topo.body_count(), 0.0), lifted_mass(topo.body_count(), 0.0);
  for (size_t i = 0; i < p.links.size(); ++i)
    (on_ground(i) ? ground_mass : lifted_mass)[topo.body_of_link[i]] += p.links[i].mass;
  std::vector<ContactPoint> out;
  const double a = 1.0 / (2.0 * std::sqrt(3.0));
  for (size_t i = 0; i < p.links.size(); ++i) {
    const Link& l = p.links[i];
    const int b = topo.body_of_link[i];
    const double carried = on_ground(i) && lifted_mass[b] > 0 ? l.mass * (1.0 + lifted_mass[b] / ground_mass[b]) : l.mass;
    const double share = 0.25 * carried;
    const double fn = share * p.sim.gravity;
    const double k = fn / p.sim.contact_sinkage;
    const double c = 2.0 * p.sim.contact_damping_ratio * std::sqrt(k * share);
    for (double sx : {1.0, -1.0})
      for (double sy : {1.0, -1.0})
        out.push_back({static_cast<int>(i), {sx * a * l.length, sy * 0.5 * l.width}, -0.5 * l.height, fn, k, c});
  }
  return out;
}

namespace {

Body::Rigid link_body(const Link& l) {
  Inertia inertia = UnitInertia::brick(0.5 * l.length, 0.5 * l.width, 0.5 * l.height) * l.mass;
  return Body::Rigid(MassProperties(l.mass, Vec3(0), inertia));
}

Transform hinge_frame(Vec2 p, double z) { return Transform(Rotation(), Vec3(p.x, p.y, z)); }

}  // namespace

SimModel::SimModel(const Project& project, const ScaleLibrary& scales)
    : project_(project), topology_(build_topology(project)), impl_(std::make_unique<SimModelImpl>()) {
  const int n = link_count();
  for (const Link& l : project.links) polygons_.push_back(scales.at(l.scale).polygon);
  for (const Joint& j : project.joints)
    servos_.push_back({j.kp, j.ki, j.kd, j.torque_limit, j.max_speed, j.lower, j.upper});
  law_.eps = project.sim.friction_eps;
  law_.temperature = project.sim.friction_temperature;
  for (int i = 0; i < n; ++i) {
    if (law_.temperature > max_dissipative_temperature(polygons_[i]))
      throw UserError(project.source_file + ": simulation.friction_temperature: " +
                      std::to_string(law_.temperature) + " is too large for scale '" +
                      project.links[i].scale + "' (max " +
                      std::to_string(max_dissipative_temperature(polygons_[i])) +
                      " keeps friction dissipative)");
  }
  contacts_ = contact_mode() ? ground_contact_points(project, topology_) : planar_contact_points(project);
  // Objects: isotropic friction through the same law, on 2 x 2 Gauss points
  // per part (body frames at their centres of mass).
  for (int k = 0; k < object_count(); ++k) {
    const WorldObject& o = project.world.objects[k];
    FrictionProfile mu;
    mu.fill(o.friction);
    polygons_.push_back(make_friction_polygon(mu));
    object_mass_.push_back(object_mass(o));
    double area = 0.0;
    for (const ObjectPart& part : o.parts) area += part.area();
    for (const ObjectPart& part : o.parts)
      for (const GroundPoint& g : part_ground_points(part))
        contacts_.push_back({n + k, g.at - object_mass_[k].com, 0.0,
                             o.mass * project.sim.gravity * g.share * part.area() / area, 0.0, 0.0});
  }
  steps_per_control_ =
      static_cast<int>(std::lround(1.0 / (project.sim.control_rate * project.sim.time_step)));

  SimModelImpl& m = *impl_;
  m.link_body.resize(body_count());
  // Planar mode: the ground plane is horizontal and hinge axes vertical, so
  // gravity does no work; each link carries its own weight (normal force m g).
  // Contact mode: free roots in 3D under gravity, on penalty ground contacts.
  for (int link : topology_.order) {
    const Link& l = project.links[link];
    int j = topology_.parent_joint[link];
    if (j < 0 && contact_mode()) {
      MobilizedBody::Free root(m.matter.Ground(), Transform(), link_body(l), Transform());
      m.link_body[link] = root.getMobilizedBodyIndex();
    } else if (j < 0) {
      MobilizedBody::Planar root(m.matter.Ground(), Transform(), link_body(l), Transform());
      m.link_body[link] = root.getMobilizedBodyIndex();
    } else {
      const Joint& jt = project.joints[j];
      MobilizedBody& parent = m.matter.updMobilizedBody(m.link_body[jt.parent]);
      MobilizedBody::Pin pin(parent, hinge_frame(jt.parent_anchor, jt.parent_anchor_z), link_body(l),
                             hinge_frame(jt.child_anchor, jt.child_anchor_z));
      m.link_body[link] = pin.getMobilizedBodyIndex();
    }
  }
  for (int k = 0; k < object_count(); ++k) {
    const double I = object_mass_[k].inertia;
    const Body::Rigid body(MassProperties(project.world.objects[k].mass, Vec3(0), Inertia(0.5 * I, 0.5 * I, I)));
    MobilizedBody::Planar free(m.matter.Ground(), Transform(), body, Transform());
    m.link_body[n + k] = free.getMobilizedBodyIndex();
  }
  if (contact_mode()) Force::Gravity(m.forces, m.matter, -ZAxis, project.sim.gravity);
  auto* friction = new FrictionElement(*this, m);
  auto* servo = new ServoElement(*this, m);
  Force::Custom(m.forces, friction);  // the force subsystem takes ownership
  Force::Custom(m.forces, servo);
  m.friction = friction;
  m.servo = servo;
  if (!contact_mode()) collision_ = build_collision_world(project);
  if (!collision_.empty()) {
    auto* bodies = new BodyContactElement(*this, m, collision_);
    Force::Custom(m.forces, bodies);
    m.body_contact = bodies;
  }
  m.system.realizeTopology();
  const State& s = m.system.getDefaultState();
  m.nu = s.getNU();
  for (const Joint& jt : project.joints) {
    const MobilizedBody& b = m.matter.getMobilizedBody(m.link_body[jt.child]);
    m.joint_u.push_back(b.getFirstUIndex(s));
    m.joint_q.push_back(b.getFirstQIndex(s));
  }
  SQUAMA_ASSERT(m.nu == planar_dofs(topology_, project) + 3 * object_count() +
                           (contact_mode() ? 3 * topology_.body_count() : 0),
                "DOF count");
  m.joints_to_root.resize(body_count());
  m.root_u.resize(body_count());
  m.root_of.resize(body_count());
  for (int i = 0; i < body_count(); ++i) {
    int link = i;
    while (link < n && topology_.parent_joint[link] >= 0) {
      m.joints_to_root[i].push_back(topology_.parent_joint[link]);
      link = project.joints[topology_.parent_joint[link]].parent;
    }
    m.root_u[i] = m.matter.getMobilizedBody(m.link_body[link]).getFirstUIndex(s);
    m.root_of[i] = link;
  }
  engine_ = resolved_engine(project.sim);
  if (engine_ == SimEngine::planar_kernel) {
    if (contact_mode() || project.sim.integrator != Integrator::implicit_euler)
      throw UserError(project.source_file +
                      ": simulation.engine: planar_kernel steps planar mode with implicit_euler only");
    kernel_ = std::make_unique<kernel::KernelModel>(kernel::compile_kernel_model(*this));
  }
}

SimModel::~SimModel() = default;

SimModel::Exclusive::Exclusive(const SimModel& model) : model_(model) {
  if (model_.users_.fetch_add(1, std::memory_order_acquire) != 0) {
    model_.users_.fetch_sub(1, std::memory_order_release);
    throw InternalError("a SimModel was used by two threads at once; build one SimModel per thread");
  }
}

SimModel::Exclusive::~Exclusive() { model_.users_.fetch_sub(1, std::memory_order_release); }

}  // namespace squama
