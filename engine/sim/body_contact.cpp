#include "engine/sim/body_contact.h"

#include <cmath>

#include "engine/sim/point_jacobian.h"
#include "engine/sim/sim_model.h"

namespace squama {

using namespace SimTK;

namespace {

// Per-state scratch and result of one force evaluation.
struct BodyContactCache {
  std::vector<Pose2> pose;     // per link
  std::vector<Vec2> velocity;  // per link origin
  std::vector<double> omega;   // per link
  std::vector<double> margin;  // per link
  std::vector<BodyContact> found;
  std::vector<BodyContactSample> samples;
};

Vec2 perp(Vec2 n) {
  return {-n.y, n.x};
}

}  // namespace

void BodyContactElement::realizeTopology(State& state) const {
  cache_ = impl_.forces.allocateCacheEntry(state, Stage::Velocity, Stage::Dynamics,
                                           new Value<BodyContactCache>(BodyContactCache{}));
}

const std::vector<BodyContactSample>& BodyContactElement::samples(const State& state) const {
  return static_cast<const Value<BodyContactCache>&>(impl_.forces.getCacheEntry(state, cache_))
      .get()
      .samples;
}

void BodyContactElement::calcForce(const State& state, Vector_<SpatialVec>& body_forces,
                                   Vector_<Vec3>&, Vector&) const {
  auto& cache =
      static_cast<Value<BodyContactCache>&>(impl_.forces.updCacheEntry(state, cache_)).upd();
  const Project& p = model_.project();
  const int n = world_.body_count();
  const double h = p.sim.time_step;
  cache.pose.resize(n);
  cache.velocity.resize(n);
  cache.omega.resize(n);
  cache.margin.resize(n);
  for (int i = 0; i < n; ++i) {
    const MobilizedBody& body = impl_.matter.getMobilizedBody(impl_.link_body[i]);
    const Transform& X = body.getBodyTransform(state);
    const SpatialVec& V = body.getBodyVelocity(state);
    cache.pose[i] = {{X.p()[0], X.p()[1]}, X.R().x()[0], X.R().x()[1]};
    cache.velocity[i] = {V[1][0], V[1][1]};
    cache.omega[i] = V[0][2];
    // How far the link's farthest point can move in a step, twice over
    // (accelerations within the step), plus 0.1 mm.
    cache.margin[i] =
        2.0 * h * (norm(cache.velocity[i]) + std::abs(cache.omega[i]) * world_.bound[i]) +
        1e-4;
  }
  find_contacts(world_, cache.pose, cache.margin, cache.found);
  cache.samples.clear();
  const WorldSettings& w = p.world;
  const double eps = p.sim.friction_eps;
  auto point_velocity = [&](int link, Vec2 at) {
    if (link < 0) return Vec2{};
    const Vec2 r = at - cache.pose[link].p;
    return cache.velocity[link] + cache.omega[link] * perp(r);
  };
  auto apply = [&](int link, Vec2 at, Vec2 f) {
    const Vec2 r = at - cache.pose[link].p;
    const MobilizedBodyIndex b = impl_.link_body[link];
    body_forces[b] += SpatialVec(Vec3(0, 0, cross(r, f)), Vec3(f.x, f.y, 0));
  };
  for (const BodyContact& c : cache.found) {
    BodyContactSample s;
    s.a = c.a;
    s.b = c.b;
    s.point = c.point;
    s.normal = c.normal;
    s.separation = c.separation;
    const Vec2 t = perp(c.normal);
    const Vec2 rel = point_velocity(c.b, c.point) - point_velocity(c.a, c.point);
    s.vn = dot(rel, c.normal);
    s.vt = dot(rel, t);
    const double ma = model_.body_mass(c.a);
    const double reduced = c.b < 0 ? ma : ma * model_.body_mass(c.b) / (ma + model_.body_mass(c.b));
    const double k = w.contact_stiffness;
    s.damping = 2.0 * w.contact_damping_ratio * std::sqrt(k * reduced) + k * h;
    s.fn = -k * c.separation - s.damping * s.vn;
    if (!(s.fn > 0.0)) continue;
    // Coulomb friction on the tangential slip, regularized as the ground's:
    // ft = -mu fn' vt / sqrt(vt^2 + eps^2), with fn' the normal force at the
    // end of the step as one body of the pair's reduced mass would see it
    // (fn looks ahead and is mostly taken back by the implicit term: at
    // impact it is many times the end-of-step force). The stepper refines
    // fn' from its solution (settle_body_contacts).
    const double inertia = reduced / h;
    s.friction_normal = s.fn * inertia / (inertia + s.damping);
    const double root = std::sqrt(s.vt * s.vt + eps * eps);
    s.ft = -w.friction * s.friction_normal * s.vt / root;
    s.friction_slope = w.friction * s.friction_normal * eps * eps / (root * root * root);
    const Vec2 f = s.fn * c.normal + s.ft * t;
    apply(c.a, c.point, -f);
    if (c.b >= 0) apply(c.b, c.point, f);
    cache.samples.push_back(s);
  }
}

namespace {

// Jn and Jt over the generalized speeds: the normal and tangential speed of b
// relative to a at the contact point.
void contact_rows(const SimModel& model, SimState& s, const BodyContactSample& c,
                  Eigen::VectorXd& jn, Eigen::VectorXd& jt) {
  const int nu = model.impl().nu;
  jn.setZero(nu);
  jt.setZero(nu);
  const Vec2 t{-c.normal.y, c.normal.x};
  auto add = [&](int link, double sign) {
    point_jacobian(model, s, link, c.point, s.Jc, s.columns);
    for (int k : s.columns) {
      jn[k] += sign * (c.normal.x * s.Jc(0, k) + c.normal.y * s.Jc(1, k));
      jt[k] += sign * (t.x * s.Jc(0, k) + t.y * s.Jc(1, k));
    }
  };
  add(c.a, -1.0);
  if (c.b >= 0) add(c.b, 1.0);
}

}  // namespace

void add_implicit_body_contact(const SimModel& model, double coefficient, SimState& s) {
  const BodyContactElement* e = model.impl().body_contact;
  s.contact_count = 0;
  if (!e) return;
  const std::vector<BodyContactSample>& samples = e->samples(s.state);
  if (s.contact_jn.size() < samples.size()) {
    s.contact_jn.resize(samples.size());
    s.contact_jt.resize(samples.size());
  }
  for (size_t i = 0; i < samples.size(); ++i) {
    const BodyContactSample& c = samples[i];
    Eigen::VectorXd& jn = s.contact_jn[i];
    Eigen::VectorXd& jt = s.contact_jt[i];
    contact_rows(model, s, c, jn, jt);
    s.A.noalias() += (coefficient * c.damping) * jn * jn.transpose();
    s.A.noalias() += (coefficient * c.friction_slope) * jt * jt.transpose();
  }
  s.contact_count = static_cast<int>(samples.size());
  s.contact_on.assign(samples.size(), 1);
}

void settle_body_contacts(const SimModel& model, double h, SimState& s) {
  if (s.contact_count == 0) return;
  const std::vector<BodyContactSample>& samples = model.impl().body_contact->samples(s.state);
  s.contact_friction_normal.resize(s.contact_count);
  for (int i = 0; i < s.contact_count; ++i)
    s.contact_friction_normal[i] = samples[i].friction_normal;
  for (int round = 0; round < 4; ++round) {
    bool changed = false;
    for (int i = 0; i < s.contact_count; ++i) {
      if (!s.contact_on[i]) continue;
      const BodyContactSample& c = samples[i];
      const Eigen::VectorXd& jn = s.contact_jn[i];
      const Eigen::VectorXd& jt = s.contact_jt[i];
      double& used = s.contact_friction_normal[i];
      // Friction scales with the normal force it was computed for.
      const double per_newton = c.friction_normal > 0 ? 1.0 / c.friction_normal : 0.0;
      const double ft = c.ft * used * per_newton, slope = c.friction_slope * used * per_newton;
      const double end_force = c.fn - h * c.damping * jn.dot(s.du);
      if (end_force < 0.0) {
        // It would pull: take it out, with the force it applied.
        s.A.noalias() -= (h * c.damping) * jn * jn.transpose();
        s.A.noalias() -= (h * slope) * jt * jt.transpose();
        s.rhs -= c.fn * jn + ft * jt;
        s.contact_on[i] = 0;
        changed = true;
        continue;
      }
      if (std::abs(end_force - used) <= 1e-3 * used + 1e-6) continue;
      const double ft_new = c.ft * end_force * per_newton,
                   slope_new = c.friction_slope * end_force * per_newton;
      s.rhs += (ft_new - ft) * jt;
      s.A.noalias() += (h * (slope_new - slope)) * jt * jt.transpose();
      used = end_force;
      changed = true;
    }
    if (!changed) return;
    s.lu.compute(s.A);
    s.du.noalias() = s.lu.solve(s.rhs);
  }
}

}  // namespace squama
