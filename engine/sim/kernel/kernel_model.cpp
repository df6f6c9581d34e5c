#include "engine/sim/kernel/kernel_model.h"

#include <fmt/format.h>

#include "engine/sim/sim_model.h"
#include "engine/util/check.h"
#include "engine/util/user_error.h"

namespace squama::kernel {

KernelModel compile_kernel_model(const SimModel& sim) {
  const Project& p = sim.project();
  const Topology& topo = sim.topology();
  SQUAMA_ASSERT(!sim.contact_mode(), "the planar kernel runs planar mode only");
  if (sim.link_count() > kMaxLinks || sim.object_count() > kMaxObjects)
    throw UserError(
        fmt::format("{}: the planar kernel holds at most {} links and {} world objects (this "
                    "project has {} and {}); set [simulation] engine = \"simbody\"",
                    p.source_file, kMaxLinks, kMaxObjects, sim.link_count(), sim.object_count()));
  KernelModel m;
  m.link_count = sim.link_count();
  m.object_count = sim.object_count();
  m.body_count = sim.body_count();
  m.joint_count = sim.joint_count();
  m.h = p.sim.time_step;
  m.eps = sim.friction_law().eps;
  const double t = sim.friction_law().temperature;
  m.inv_temperature = t > 0.0 ? 1.0 / t : 0.0;
  m.max_speed = p.sim.max_speed;
  m.body.resize(m.body_count);
  m.joint_u.assign(m.joint_count, -1);
  // Coordinates in Simbody's order: the links as SimModel adds them
  // (topology order: a root's theta, x, y, a hinge's angle), then the objects.
  int u = 0;
  for (int link : topo.order) {
    Body& b = m.body[link];
    const Link& l = p.links[link];
    b.mass = l.mass;
    b.inertia = l.mass * (l.length * l.length + l.width * l.width) / 12.0;
    const int j = topo.parent_joint[link];
    b.u = u;
    if (j < 0) {
      b.root = link;
      u += 3;
    } else {
      const Joint& jt = p.joints[j];
      b.parent = jt.parent;
      b.joint = j;
      b.parent_anchor = jt.parent_anchor;
      b.child_anchor = jt.child_anchor;
      b.root = m.body[jt.parent].root;
      m.joint_u[j] = u;
      u += 1;
    }
    m.order.push_back(link);
  }
  for (int k = 0; k < m.object_count; ++k) {
    Body& b = m.body[m.link_count + k];
    b.mass = p.world.objects[k].mass;
    b.inertia = sim.object_mass_properties(k).inertia;
    m.object_com.push_back(sim.object_mass_properties(k).com);
    b.u = u;
    b.root = m.link_count + k;
    u += 3;
    m.order.push_back(m.link_count + k);
  }
  m.nu = u;
  SQUAMA_ASSERT(m.nu <= kMaxDofs, "kernel DOF capacity");
  for (int link = 0; link < m.link_count; ++link) {
    Body& b = m.body[link];
    for (int at = link; topo.parent_joint[at] >= 0; at = p.joints[topo.parent_joint[at]].parent)
      b.path[b.depth++] = topo.parent_joint[at];
  }
  for (int b = 0; b < m.body_count; ++b) {
    const FrictionPolygon& fp = sim.polygon(b);
    Polygon& poly = m.polygon.emplace_back();
    poly.count = fp.count;
    for (int i = 0; i < fp.count; ++i) poly.vertex[i] = fp.vertex[i];
    poly.mu0 = fp.mu[0];
  }
  if (static_cast<int>(sim.contacts().size()) > kMaxGroundContacts)
    throw UserError(fmt::format(
        "{}: the planar kernel holds at most {} ground contact points (this project has "
        "{}); set [simulation] engine = \"simbody\"",
        p.source_file, kMaxGroundContacts, sim.contacts().size()));
  // Contacts come grouped by body (SimModel adds each link's, then each object's).
  for (const ContactPoint& c : sim.contacts()) {
    const int k = static_cast<int>(m.contact.size());
    Body& b = m.body[c.link];
    if (b.contact_end == 0) b.contact_begin = k;
    SQUAMA_ASSERT(b.contact_end == 0 || b.contact_end == k, "ground contacts grouped by body");
    b.contact_end = k + 1;
    m.contact.push_back({c.link, c.local, c.fn});
  }
  for (int j = 0; j < m.joint_count; ++j) m.servo.push_back(sim.servo(j));
  for (const Link& l : p.links) m.link_half_length.push_back(0.5 * l.length);
  m.collision = sim.collision_world();
  m.contact_stiffness = p.world.contact_stiffness;
  m.contact_damping_ratio = p.world.contact_damping_ratio;
  m.contact_friction = p.world.friction;
  return m;
}

}  // namespace squama::kernel
