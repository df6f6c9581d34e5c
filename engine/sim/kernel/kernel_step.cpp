#include "engine/sim/kernel/kernel_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/sim/kernel/kernel_lu.h"
#include "engine/sim/kernel/kernel_math.h"

namespace squama::kernel {

namespace {

Vec2 perp(Vec2 a) {
  return {-a.y, a.x};
}

// Maximal-dissipation support per unit normal force (friction_polygon.h's
// support_exact): the vertex minimizing v . p; on a tie with a neighbour, the
// point of that edge opposite v.
Vec2 support_exact(const Polygon& poly, Vec2 v) {
  const double speed = norm(v);
  if (speed == 0.0) return {0.0, 0.0};
  double best = std::numeric_limits<double>::infinity();
  int arg = 0;
  for (int j = 0; j < poly.count; ++j) {
    const double d = dot(v, poly.vertex[j]);
    if (d < best) {
      best = d;
      arg = j;
    }
  }
  const double tie = 1e-12 * speed * poly.mu0 * 8.0;
  const int prev = (arg + poly.count - 1) % poly.count, next = (arg + 1) % poly.count;
  const int other = dot(v, poly.vertex[next]) - best <= tie   ? next
                    : dot(v, poly.vertex[prev]) - best <= tie ? prev
                                                              : -1;
  if (other < 0) return poly.vertex[arg];
  const Vec2 a = poly.vertex[arg], b = poly.vertex[other];
  const Vec2 q = (best / (speed * speed)) * v;
  const double t = std::clamp(dot(q - a, b - a) / dot(b - a, b - a), 0.0, 1.0);
  return a + t * (b - a);
}

// Softmax-weighted vertices (support_smoothed), weights below e^-40 skipped;
// `speed` = |v|.
Vec2 support(const Polygon& poly, Vec2 v, double speed, double inv_t) {
  if (inv_t <= 0.0) return support_exact(poly, v);
  double score[8];
  double best = std::numeric_limits<double>::infinity();
  const double inv = 1.0 / speed;
  for (int j = 0; j < poly.count; ++j) {
    score[j] = dot(v, poly.vertex[j]) * inv;
    best = std::min(best, score[j]);
  }
  double wsum = 0.0;
  Vec2 f{0.0, 0.0};
  for (int j = 0; j < poly.count; ++j) {
    const double z = (score[j] - best) * inv_t;
    if (z > 40.0) continue;
    const double w = exp_neg(-z);
    wsum += w;
    f = f + w * poly.vertex[j];
  }
  return (1.0 / wsum) * f;
}

// Link heading (its x axis, normalized) turned by the design orientation:
// the scale frame in the world.
Vec2 scale_frame(const Pose2& x, Vec2 design) {
  double lc = x.c, ls = x.s;
  const double len = std::sqrt(lc * lc + ls * ls);
  if (len > 0) {
    lc /= len;
    ls /= len;
  }
  return {lc * design.x - ls * design.y, ls * design.x + lc * design.y};
}

// The friction of every ground contact at the state, as samples.
void friction_samples(const KernelModel& m, State& s) {
  // Each body's scale frame once (its contacts share it).
  for (int b = 0; b < m.body_count; ++b) s.frame[b] = scale_frame(s.pose[b], s.design[b]);
  for (size_t k = 0; k < m.contact.size(); ++k) {
    const GroundContact& c = m.contact[k];
    const Pose2& x = s.pose[c.body];
    const Vec2 r = x.rotate_only(c.local);
    const Vec2 v = s.velocity[c.body] + s.omega[c.body] * perp(r);
    GroundSample& g = s.ground[k];
    g.point = x.p + r;
    g.velocity = v;
    g.fn = c.fn;
    g.force = {0.0, 0.0};
    g.unit_force = {0.0, 0.0};
    const double speed = norm(v);
    g.speed = speed;
    if (speed == 0.0 || c.fn <= 0.0) continue;
    const Vec2 sf = s.frame[c.body];
    const Vec2 unit = support(m.polygon[c.body], rotate(v, sf.x, -sf.y), speed, m.inv_temperature);
    // force = fn s(|v|) R unit, s(|v|) = |v| / sqrt(|v|^2 + eps^2) (eps > 0: read-checked).
    g.root = std::sqrt(speed * speed + m.eps * m.eps);
    g.unit_force = rotate(unit, sf.x, sf.y);
    g.force = (c.fn * speed / g.root) * g.unit_force;
  }
}

Vec2 point_velocity(const State& s, int body, Vec2 at) {
  if (body < 0) return {};
  return s.velocity[body] + s.omega[body] * perp(at - s.pose[body].p);
}

// The point Jacobian of `body` at world point pw: its non-zero columns (the
// root's theta, x, y, then the hinges on the path) into cols / jx / jy.
int point_jacobian(const KernelModel& m, const State& s, int body, Vec2 pw, int* cols, double* jx,
                   double* jy) {
  const Body& b = m.body[body];
  const int ru = m.body[b.root].u;
  const Vec2 o = s.pose[b.root].p;
  cols[0] = ru;
  jx[0] = -(pw.y - o.y);
  jy[0] = pw.x - o.x;
  cols[1] = ru + 1;
  jx[1] = 1.0;
  jy[1] = 0.0;
  cols[2] = ru + 2;
  jx[2] = 0.0;
  jy[2] = 1.0;
  int n = 3;
  for (int d = 0; d < b.depth; ++d) {
    const int j = b.path[d];
    cols[n] = m.joint_u[j];
    jx[n] = -(pw.y - s.joint_world[j].y);
    jy[n] = pw.x - s.joint_world[j].x;
    ++n;
  }
  return n;
}

// Dense rows jn, jt over u: normal and tangential speed of b relative to a.
void contact_rows(const KernelModel& m, const State& s, const ContactSample& c, double* jn,
                  double* jt) {
  std::fill(jn, jn + m.nu, 0.0);
  std::fill(jt, jt + m.nu, 0.0);
  const Vec2 t = perp(c.normal);
  int cols[kMaxDepth + 3];
  double jx[kMaxDepth + 3], jy[kMaxDepth + 3];
  auto add = [&](int body, double sign) {
    const int n = point_jacobian(m, s, body, c.point, cols, jx, jy);
    for (int i = 0; i < n; ++i) {
      jn[cols[i]] += sign * (c.normal.x * jx[i] + c.normal.y * jy[i]);
      jt[cols[i]] += sign * (t.x * jx[i] + t.y * jy[i]);
    }
  };
  add(c.a, -1.0);
  if (c.b >= 0) add(c.b, 1.0);
}

// A += c v v^T (row-major n x n).
void add_outer(double* A, int n, double c, const double* v) {
  for (int r = 0; r < n; ++r) {
    if (v[r] == 0.0) continue;
    const double cr = c * v[r];
    for (int k = 0; k < n; ++k) A[r * n + k] += cr * v[k];
  }
}

}  // namespace

void prepare_state(const KernelModel& m, State& s) {
  const int n = m.collision.body_count();
  s.contact_pose.assign(n, Pose2{});
  s.contact_margin.assign(n, 0.0);
  size_t most = 0;
  for (const auto& pair : m.collision.body_pairs)
    most += 2 * m.collision.bodies[pair[0]].size() * m.collision.bodies[pair[1]].size();
  for (int l = 0; l < n; ++l) most += 2 * m.collision.statics.size() * m.collision.bodies[l].size();
  s.found.reserve(most);
}

void update_kinematics(const KernelModel& m, State& s) {
  for (int b : m.order) {
    const Body& body = m.body[b];
    Pose2& x = s.pose[b];
    if (body.parent < 0) {
      const SinCos r = sincos(s.q[body.u]);
      x = {{s.q[body.u + 1], s.q[body.u + 2]}, r.c, r.s};
      s.omega[b] = s.u[body.u];
      s.velocity[b] = {s.u[body.u + 1], s.u[body.u + 2]};
      continue;
    }
    // X_PB = X_PF X_FM(q) X_MB: the hinge at parent_anchor, this body's
    // origin at -child_anchor from it, turned by q.
    const Pose2& xp = s.pose[body.parent];
    const SinCos r = sincos(s.q[body.u]);
    const Vec2 in_parent = body.parent_anchor + rotate(-body.child_anchor, r.c, r.s);
    x.c = xp.c * r.c - xp.s * r.s;
    x.s = xp.s * r.c + xp.c * r.s;
    x.p = xp.p + xp.rotate_only(in_parent);
    const Vec2 hinge = x.apply(body.child_anchor);
    s.joint_world[body.joint] = hinge;
    const double wp = s.omega[body.parent];
    s.omega[b] = wp + s.u[body.u];
    const Vec2 v_hinge = s.velocity[body.parent] + wp * perp(hinge - xp.p);
    s.velocity[b] = v_hinge + s.omega[b] * perp(x.p - hinge);
  }
  s.kinematics_valid = true;
}

void ground_forces(const KernelModel& m, State& s) {
  if (!s.kinematics_valid) update_kinematics(m, s);
  friction_samples(m, s);
}

void body_contact_forces(const KernelModel& m, State& s) {
  s.contact_count = 0;
  const CollisionWorld& w = m.collision;
  if (w.empty()) return;
  if (!s.kinematics_valid) update_kinematics(m, s);
  const int n = w.body_count();
  for (int i = 0; i < n; ++i) {
    s.contact_pose[i] = s.pose[i];
    // How far the body's farthest point can move in a step, twice over
    // (accelerations within the step), plus 0.1 mm.
    s.contact_margin[i] =
        2.0 * m.h * (norm(s.velocity[i]) + std::abs(s.omega[i]) * w.bound[i]) + 1e-4;
  }
  find_contacts(w, s.contact_pose, s.contact_margin, s.found);
  for (const BodyContact& c : s.found) {
    if (s.contact_count == kMaxBodyContacts) break;
    ContactSample& cs = s.contact[s.contact_count];
    cs = ContactSample{};
    cs.a = c.a;
    cs.b = c.b;
    cs.point = c.point;
    cs.normal = c.normal;
    cs.separation = c.separation;
    const Vec2 t = perp(c.normal);
    const Vec2 rel = point_velocity(s, c.b, c.point) - point_velocity(s, c.a, c.point);
    cs.vn = dot(rel, c.normal);
    cs.vt = dot(rel, t);
    const double ma = m.body[c.a].mass;
    const double reduced = c.b < 0 ? ma : ma * m.body[c.b].mass / (ma + m.body[c.b].mass);
    const double k = m.contact_stiffness;
    cs.damping = 2.0 * m.contact_damping_ratio * std::sqrt(k * reduced) + k * m.h;
    cs.fn = -k * c.separation - cs.damping * cs.vn;
    if (!(cs.fn > 0.0)) continue;
    const double inertia = reduced / m.h;
    cs.friction_normal = cs.fn * inertia / (inertia + cs.damping);
    const double root = std::sqrt(cs.vt * cs.vt + m.eps * m.eps);
    cs.ft = -m.contact_friction * cs.friction_normal * cs.vt / root;
    cs.friction_slope =
        m.contact_friction * cs.friction_normal * m.eps * m.eps / (root * root * root);
    ++s.contact_count;
  }
}

void generalized_force(const KernelModel& m, State& s) {
  // Applied forces per body, at its origin.
  for (int b = 0; b < m.body_count; ++b) {
    s.force[b] = {0.0, 0.0};
    s.torque[b] = 0.0;
  }
  friction_samples(m, s);
  for (size_t k = 0; k < m.contact.size(); ++k) {
    const int b = m.contact[k].body;
    const Vec2 f = s.ground[k].force;
    s.force[b] = s.force[b] + f;
    s.torque[b] += cross(s.ground[k].point - s.pose[b].p, f);
  }
  body_contact_forces(m, s);
  for (int i = 0; i < s.contact_count; ++i) {
    const ContactSample& c = s.contact[i];
    const Vec2 f = c.fn * c.normal + c.ft * perp(c.normal);
    s.force[c.a] = s.force[c.a] - f;
    s.torque[c.a] += cross(c.point - s.pose[c.a].p, -f);
    if (c.b >= 0) {
      s.force[c.b] = s.force[c.b] + f;
      s.torque[c.b] += cross(c.point - s.pose[c.b].p, f);
    }
  }
  // Inertial forces: -m a_bias, the origin's acceleration at u' = 0
  // (centripetal terms down the tree; a root's coordinates are inertial).
  std::array<Vec2, kMaxBodies>& accel = s.accel;
  for (int b : m.order) {
    const Body& body = m.body[b];
    if (body.parent < 0) {
      accel[b] = {0.0, 0.0};
    } else {
      const Vec2 hinge = s.joint_world[body.joint];
      const double wp = s.omega[body.parent], wb = s.omega[b];
      const Vec2 a_hinge = accel[body.parent] - (wp * wp) * (hinge - s.pose[body.parent].p);
      accel[b] = a_hinge - (wb * wb) * (s.pose[b].p - hinge);
    }
    s.force[b] = s.force[b] - body.mass * accel[b];
  }
  // Backward pass: each subtree's force and moment, projected on the hinge
  // (moment about its axis) or on the root's theta, x, y.
  for (auto it = m.order.rbegin(); it != m.order.rend(); ++it) {
    const int b = *it;
    const Body& body = m.body[b];
    if (body.parent < 0) {
      s.f[body.u] = s.torque[b];
      s.f[body.u + 1] = s.force[b].x;
      s.f[body.u + 2] = s.force[b].y;
      continue;
    }
    const Vec2 hinge = s.joint_world[body.joint];
    s.f[body.u] = s.torque[b] + cross(s.pose[b].p - hinge, s.force[b]);
    const int p = body.parent;
    s.torque[p] += s.torque[b] + cross(s.pose[b].p - s.pose[p].p, s.force[b]);
    s.force[p] = s.force[p] + s.force[b];
  }
  for (int j = 0; j < m.joint_count; ++j) {
    const int k = m.joint_u[j];
    s.f[k] += servo_torque(m.servo[j], s.setpoint[j], s.q[k], s.u[k], s.integral[j]).torque;
  }
}

void mass_matrix(const KernelModel& m, State& s) {
  const int n = m.nu;
  double* M = s.mass.data();
  std::fill(M, M + n * n, 0.0);
  // Per body: rotation columns (root theta and each hinge on the path) move
  // the centre c as z x (c - pivot) and turn it at unit rate; the root's x, y
  // columns translate it (engine/sim/planar_mass_matrix.h, term for term).
  int cols[kMaxDepth + 1];
  double jx[kMaxDepth + 1], jy[kMaxDepth + 1];
  for (int b = 0; b < m.body_count; ++b) {
    const Body& body = m.body[b];
    const Vec2 c = s.pose[b].p;
    const int ru = m.body[body.root].u;
    int r = 0;
    auto rotation = [&](int col, Vec2 pivot) {
      cols[r] = col;
      jx[r] = -(c.y - pivot.y);
      jy[r] = c.x - pivot.x;
      ++r;
    };
    rotation(ru, s.pose[body.root].p);
    for (int d = 0; d < body.depth; ++d)
      rotation(m.joint_u[body.path[d]], s.joint_world[body.path[d]]);
    for (int a = 0; a < r; ++a) {
      for (int k = 0; k < r; ++k)
        M[cols[a] * n + cols[k]] += body.mass * (jx[a] * jx[k] + jy[a] * jy[k]) + body.inertia;
      M[cols[a] * n + ru + 1] += body.mass * jx[a];
      M[(ru + 1) * n + cols[a]] += body.mass * jx[a];
      M[cols[a] * n + ru + 2] += body.mass * jy[a];
      M[(ru + 2) * n + cols[a]] += body.mass * jy[a];
    }
    M[(ru + 1) * n + ru + 1] += body.mass;
    M[(ru + 2) * n + ru + 2] += body.mass;
  }
}

namespace {

// The implicit system's mass and friction part, A = M - h Jc^T D Jc, in one
// backward pass (composite-rigid-body style): each body's 3 x 3 block over a
// planar twist (omega, v) about its root's origin holds its inertia and its
// contacts' friction terms (D = ds g v^T is rank one); blocks add up the
// tree, and A(i, k) = S_i^T C S_k with C the block of the deeper of the two
// coordinates and S a coordinate's unit twist (a hinge turns about its axis).
void implicit_system(const KernelModel& m, State& s, double h) {
  const int n = m.nu;
  double* A = s.system.data();
  std::fill(A, A + n * n, 0.0);
  for (int b = 0; b < m.body_count; ++b) {
    const Body& body = m.body[b];
    const Vec2 o = s.pose[body.root].p;
    const Vec2 c = s.pose[b].p - o;
    std::array<double, 9>& L = s.composite[b];
    const double mc_y = body.mass * c.y, mc_x = body.mass * c.x;
    L = {body.mass * dot(c, c) + body.inertia,
         -mc_y,
         mc_x,
         -mc_y,
         body.mass,
         0.0,
         mc_x,
         0.0,
         body.mass};
    for (int k = body.contact_begin; k < body.contact_end; ++k) {
      const GroundSample& g = s.ground[k];
      // d(force)/dv of the speed regularization: fn eps^2 / (|v|^2 + eps^2)^(3/2) g v^T / |v|.
      if (g.speed == 0.0 || g.fn <= 0.0) continue;
      const double f = -h * (g.fn * m.eps * m.eps / (g.root * g.root * g.root * g.speed));
      const Vec2 p = g.point - o;
      const double a[3] = {f * cross(p, g.unit_force), f * g.unit_force.x, f * g.unit_force.y};
      const double w[3] = {cross(p, g.velocity), g.velocity.x, g.velocity.y};
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) L[3 * r + col] += a[r] * w[col];
    }
  }
  for (auto it = m.order.rbegin(); it != m.order.rend(); ++it) {
    const Body& body = m.body[*it];
    if (body.parent < 0) continue;
    std::array<double, 9>& P = s.composite[body.parent];
    const std::array<double, 9>& C = s.composite[*it];
    for (int e = 0; e < 9; ++e) P[e] += C[e];
  }
  for (int b : m.order) {
    const Body& body = m.body[b];
    const std::array<double, 9>& C = s.composite[b];
    const int ru = m.body[body.root].u;
    if (body.parent < 0) {  // the root's theta, x, y: unit twists about its origin
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) A[(ru + r) * n + ru + col] = C[3 * r + col];
      continue;
    }
    // This hinge's twist: turning about its axis at q (relative to the root's origin).
    auto twist = [&](int joint) {
      const Vec2 q = s.joint_world[joint] - s.pose[body.root].p;
      return std::array<double, 3>{1.0, q.y, -q.x};
    };
    const std::array<double, 3> S = twist(body.joint);
    double cs[3], rs[3];  // C S and S^T C
    for (int r = 0; r < 3; ++r) {
      cs[r] = C[3 * r] * S[0] + C[3 * r + 1] * S[1] + C[3 * r + 2] * S[2];
      rs[r] = S[0] * C[r] + S[1] * C[3 + r] + S[2] * C[6 + r];
    }
    const int d = body.u;
    A[d * n + d] = S[0] * cs[0] + S[1] * cs[1] + S[2] * cs[2];
    for (int k = 1; k < body.depth; ++k) {  // the hinges above it
      const std::array<double, 3> Si = twist(body.path[k]);
      const int i = m.joint_u[body.path[k]];
      A[i * n + d] = Si[0] * cs[0] + Si[1] * cs[1] + Si[2] * cs[2];
      A[d * n + i] = rs[0] * Si[0] + rs[1] * Si[1] + rs[2] * Si[2];
    }
    for (int r = 0; r < 3; ++r) {  // the root's unit twists
      A[(ru + r) * n + d] = cs[r];
      A[d * n + ru + r] = rs[r];
    }
  }
}

void add_implicit_body_contact(const KernelModel& m, State& s, double h) {
  for (int i = 0; i < s.contact_count; ++i) {
    const ContactSample& c = s.contact[i];
    double* jn = s.contact_jn[i].data();
    double* jt = s.contact_jt[i].data();
    contact_rows(m, s, c, jn, jt);
    add_outer(s.system.data(), m.nu, h * c.damping, jn);
    add_outer(s.system.data(), m.nu, h * c.friction_slope, jt);
    s.contact_on[i] = 1;
  }
}

void solve(const KernelModel& m, State& s) {
  const int n = m.nu;
  std::copy(s.system.begin(), s.system.begin() + n * n, s.lu.begin());
  lu_factor(s.lu.data(), n, s.pivot.data());
  std::copy(s.rhs.begin(), s.rhs.begin() + n, s.du.begin());
  lu_solve(s.lu.data(), n, s.pivot.data(), s.du.data());
}

double row_dot(const double* a, const double* b, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += a[i] * b[i];
  return sum;
}

// engine/sim/body_contact.h's settle_body_contacts: a contact that would pull
// at the step's end leaves the system; friction follows the end-of-step
// normal force; re-solve, up to four rounds.
void settle_body_contacts(const KernelModel& m, State& s, double h) {
  if (s.contact_count == 0) return;
  const int n = m.nu;
  for (int i = 0; i < s.contact_count; ++i) s.contact_used[i] = s.contact[i].friction_normal;
  for (int round = 0; round < 4; ++round) {
    bool changed = false;
    for (int i = 0; i < s.contact_count; ++i) {
      if (!s.contact_on[i]) continue;
      const ContactSample& c = s.contact[i];
      const double* jn = s.contact_jn[i].data();
      const double* jt = s.contact_jt[i].data();
      double& used = s.contact_used[i];
      const double per_newton = c.friction_normal > 0 ? 1.0 / c.friction_normal : 0.0;
      const double ft = c.ft * used * per_newton, slope = c.friction_slope * used * per_newton;
      const double end_force = c.fn - h * c.damping * row_dot(jn, s.du.data(), n);
      if (end_force < 0.0) {
        add_outer(s.system.data(), n, -(h * c.damping), jn);
        add_outer(s.system.data(), n, -(h * slope), jt);
        for (int r = 0; r < n; ++r) s.rhs[r] -= c.fn * jn[r] + ft * jt[r];
        s.contact_on[i] = 0;
        changed = true;
        continue;
      }
      if (std::abs(end_force - used) <= 1e-3 * used + 1e-6) continue;
      const double ft_new = c.ft * end_force * per_newton,
                   slope_new = c.friction_slope * end_force * per_newton;
      for (int r = 0; r < n; ++r) s.rhs[r] += (ft_new - ft) * jt[r];
      add_outer(s.system.data(), n, h * (slope_new - slope), jt);
      used = end_force;
      changed = true;
    }
    if (!changed) return;
    solve(m, s);
  }
}

}  // namespace

void step(const KernelModel& m, State& s) {
  const double h = m.h;
  const int n = m.nu;
  // 1. Servo setpoints slew toward their targets.
  for (int j = 0; j < m.joint_count; ++j)
    s.setpoint[j] = slew(s.setpoint[j], s.targets[j], m.servo[j].max_speed, h);
  // 2. Every force at (q, u).
  update_kinematics(m, s);
  generalized_force(m, s);
  std::copy(s.f.begin(), s.f.begin() + n, s.rhs.begin());
  // 3. (M - h Jc^T D Jc + h (d + h k) P + contacts) du = forces with the servo's implicit part.
  if (s.record_terms) mass_matrix(m, s);
  implicit_system(m, s, h);
  for (int j = 0; j < m.joint_count; ++j) {
    const int k = m.joint_u[j];
    const ServoTorque t = servo_torque(m.servo[j], s.setpoint[j], s.q[k], s.u[k], s.integral[j]);
    s.system[k * n + k] += h * (t.implicit_d + h * t.implicit_k);
    s.stiffness[j] = t.implicit_k;
  }
  for (int j = 0; j < m.joint_count; ++j)
    s.rhs[m.joint_u[j]] -= h * s.stiffness[j] * s.u[m.joint_u[j]];
  add_implicit_body_contact(m, s, h);
  solve(m, s);
  settle_body_contacts(m, s, h);
  // 4. Semi-implicit Euler.
  for (int i = 0; i < n; ++i) s.u[i] += h * s.du[i];
  for (int i = 0; i < n; ++i) s.q[i] += h * s.u[i];
  // 5. Integral of the tracking error, frozen while saturated.
  for (int j = 0; j < m.joint_count; ++j) {
    const ServoParams& sp = m.servo[j];
    if (sp.ki <= 0.0) continue;
    const int k = m.joint_u[j];
    const double e = s.setpoint[j] - s.q[k];
    const double pid = sp.kp * e + sp.ki * s.integral[j];
    if (std::abs(pid) < sp.torque_limit) s.integral[j] += h * e;
  }
  s.time += h;
  ++s.steps;
  s.kinematics_valid = false;
}

double kinetic_energy(const KernelModel& m, State& s) {
  if (!s.kinematics_valid) update_kinematics(m, s);
  double ke = 0.0;
  for (int b = 0; b < m.body_count; ++b)
    ke += 0.5 * (m.body[b].mass * dot(s.velocity[b], s.velocity[b]) +
                 m.body[b].inertia * s.omega[b] * s.omega[b]);
  return ke;
}

}  // namespace squama::kernel
