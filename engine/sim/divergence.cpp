#include "engine/sim/divergence.h"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/sim/kernel/kernel_step.h"
#include "engine/sim/link_kinematics.h"
#include "engine/sim/sim_model.h"
#include "engine/sim/sim_model_impl.h"
#include "engine/sim/simbody_guard.h"

namespace squama {

namespace {

[[noreturn]] void throw_nonfinite(const SimModel& model, double time, const std::string& link) {
  throw SimulationDiverged(fmt::format(
      "{}: simulation diverged at t = {:.4f} s: the state of link '{}' became non-finite "
      "(NaN/inf); try a smaller simulation.time_step or softer servo gains",
      model.project().source_file, time, link));
}

// Each link's fastest point (origin speed + |omega| half its length), then
// each object's (its farthest part's reach).
template <class LinkSpeed, class ObjectSpeed>
void check_speeds(const SimModel& model, double time, LinkSpeed&& link_speed,
                  ObjectSpeed&& object_speed) {
  const Project& p = model.project();
  const double vmax = p.sim.max_speed;
  auto check = [&](const char* kind, const std::string& name, double speed, const char* remedy) {
    if (speed > vmax)
      throw SimulationDiverged(
          fmt::format("{}: simulation diverged at t = {:.4f} s: {} '{}' reached {:.3g} m/s "
                      "(simulation.max_speed = {} m/s); try a smaller simulation.time_step or {}",
                      p.source_file, time, kind, name, speed, vmax, remedy));
  };
  for (int i = 0; i < model.link_count(); ++i)
    check("link", p.links[i].name, link_speed(i), "softer servo gains");
  for (int k = 0; k < model.object_count(); ++k)
    check("object", p.world.objects[k].name, object_speed(k), "a heavier object");
}

}  // namespace

void check_diverged(const SimModel& model, const SimTK::State& st) {
  const SimTK::Vector& u = st.getU();
  const SimTK::Vector& q = st.getQ();
  const Project& p = model.project();
  const double vmax = p.sim.max_speed;
  bool finite = true, fast = false;
  for (int i = 0; i < u.size(); ++i) {
    finite = finite && std::isfinite(u[i]) && std::isfinite(q[i]);
    fast = fast || std::abs(u[i]) > vmax;  // cheap trigger for the exact per-link check
  }
  const SimModelImpl& m = model.impl();
  if (!finite) {
    // Name the first link whose mobilizer coordinates went bad.
    std::string link = "?";
    for (int i = 0; i < model.link_count() && link == "?"; ++i) {
      const SimTK::MobilizedBody& b = m.matter.getMobilizedBody(m.link_body[i]);
      for (int k = 0; k < b.getNumU(st); ++k)
        if (!std::isfinite(u[b.getFirstUIndex(st) + k])) link = p.links[i].name;
      for (int k = 0; k < b.getNumQ(st); ++k)
        if (!std::isfinite(q[b.getFirstQIndex(st) + k])) link = p.links[i].name;
    }
    throw_nonfinite(model, st.getTime(), link);
  }
  if (!fast) return;
  std::vector<Vec2> lin;
  std::vector<double> ang;
  link_velocities(model, st, lin, ang);
  check_speeds(
      model, st.getTime(),
      [&](int i) { return norm(lin[i]) + std::abs(ang[i]) * 0.5 * p.links[i].length; },
      [&](int k) {
        const int body = model.link_count() + k;
        const int r = m.root_u[body];
        return std::hypot(u[r + 1], u[r + 2]) +
               std::abs(u[r]) * model.collision_world().bound[body];
      });
}

void check_diverged(const SimModel& model, kernel::State& s) {
  const kernel::KernelModel& m = *model.kernel();
  bool finite = true, fast = false;
  for (int i = 0; i < m.nu; ++i) {
    finite = finite && std::isfinite(s.u[i]) && std::isfinite(s.q[i]);
    fast = fast || std::abs(s.u[i]) > m.max_speed;
  }
  if (!finite) {
    // The first link (project order) whose own coordinates went bad.
    std::string link = "?";
    for (int i = 0; i < model.link_count() && link == "?"; ++i) {
      const kernel::Body& b = m.body[i];
      for (int k = b.u; k < b.u + (b.parent < 0 ? 3 : 1); ++k)
        if (!std::isfinite(s.u[k]) || !std::isfinite(s.q[k])) link = model.project().links[i].name;
    }
    throw_nonfinite(model, s.time, link);
  }
  if (!fast) return;
  kernel::update_kinematics(m, s);
  check_speeds(
      model, s.time,
      [&](int i) { return norm(s.velocity[i]) + std::abs(s.omega[i]) * m.link_half_length[i]; },
      [&](int k) {
        const int r = m.body[m.link_count + k].u;
        return std::hypot(s.u[r + 1], s.u[r + 2]) +
               std::abs(s.u[r]) * model.collision_world().bound[m.link_count + k];
      });
}

}  // namespace squama
