#include "engine/sim/kernel/kernel_reset.h"

#include <cmath>

#include "engine/model/rest_pose.h"
#include "engine/sim/kernel/kernel_math.h"

namespace squama::kernel {

namespace {

// An angle as a Planar mobilizer's theta holds it: within (-pi, pi].
double planar_angle(double theta) {
  constexpr double kPi = 3.14159265358979323846, kTwoPi = 2.0 * kPi;
  if (theta > -kPi && theta <= kPi) return theta;
  return theta - kTwoPi * std::floor((theta + kPi) / kTwoPi);
}

Vec2 turned(Vec2 a, double angle) {
  const SinCos r = sincos(angle);
  return rotate(a, r.c, r.s);
}

}  // namespace

void reset(const KernelModel& m, const Project& p, const Topology& topo,
           const std::vector<double>& orientation, State& s) {
  s.q.fill(0.0);
  s.u.fill(0.0);
  for (int i = 0; i < m.link_count; ++i) {
    const SinCos r = sincos(orientation[i]);
    s.design[i] = {r.c, r.s};
  }
  for (int k = 0; k < m.object_count; ++k) s.design[m.link_count + k] = {1.0, 0.0};
  for (int j = 0; j < m.joint_count; ++j) s.q[m.joint_u[j]] = p.joints[j].rest_angle;
  const std::vector<LinkPose> pose = rest_poses(p, topo);
  for (int body = 0; body < topo.body_count(); ++body) {
    const int root = topo.roots[body];
    const int ru = m.body[root].u;
    s.q[ru] = planar_angle(pose[root].theta);
    s.q[ru + 1] = pose[root].x;
    s.q[ru + 2] = pose[root].y;
    // Rigid-body motion given for the reference link.
    const BodyInitial& init = initial_for_body(p, topo, body);
    const int ref = init.link_index >= 0 ? init.link_index : root;
    const Vec2 r{pose[root].x - pose[ref].x, pose[root].y - pose[ref].y};
    const double w = init.angular_velocity;
    s.u[ru] = w;
    s.u[ru + 1] = init.velocity.x - w * r.y;
    s.u[ru + 2] = init.velocity.y + w * r.x;
  }
  for (int k = 0; k < m.object_count; ++k) {
    const WorldObject& o = p.world.objects[k];
    const int ru = m.body[m.link_count + k].u;
    const Vec2 r = turned(m.object_com[k], o.heading);
    s.q[ru] = planar_angle(o.heading);
    s.q[ru + 1] = o.position.x + r.x;
    s.q[ru + 2] = o.position.y + r.y;
    const double w = o.angular_velocity;
    s.u[ru] = w;
    s.u[ru + 1] = o.velocity.x - w * r.y;
    s.u[ru + 2] = o.velocity.y + w * r.x;
  }
  for (int j = 0; j < m.joint_count; ++j) {
    s.targets[j] = p.joints[j].rest_angle;
    s.setpoint[j] = s.targets[j];
    s.integral[j] = 0.0;
  }
  s.time = 0.0;
  s.steps = 0;
  s.kinematics_valid = false;
}

void place_object(const KernelModel& m, int k, Vec2 position, double heading, State& s) {
  const int ru = m.body[m.link_count + k].u;
  const Vec2 c = position + turned(m.object_com[k], heading);
  s.q[ru] = planar_angle(heading);
  s.q[ru + 1] = c.x;
  s.q[ru + 2] = c.y;
  s.u[ru] = s.u[ru + 1] = s.u[ru + 2] = 0.0;
  s.kinematics_valid = false;
}

}  // namespace squama::kernel
