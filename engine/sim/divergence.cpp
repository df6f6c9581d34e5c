#include "engine/sim/divergence.h"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/sim/link_kinematics.h"
#include "engine/sim/sim_model.h"
#include "engine/sim/sim_model_impl.h"
#include "engine/sim/simbody_guard.h"

namespace squama {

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
  if (!finite) {
    // Name the first link whose mobilizer coordinates went bad.
    const SimModelImpl& m = model.impl();
    std::string link = "?";
    for (int i = 0; i < model.link_count() && link == "?"; ++i) {
      const SimTK::MobilizedBody& b = m.matter.getMobilizedBody(m.link_body[i]);
      for (int k = 0; k < b.getNumU(st); ++k)
        if (!std::isfinite(u[b.getFirstUIndex(st) + k])) link = p.links[i].name;
      for (int k = 0; k < b.getNumQ(st); ++k)
        if (!std::isfinite(q[b.getFirstQIndex(st) + k])) link = p.links[i].name;
    }
    throw SimulationDiverged(fmt::format(
        "{}: simulation diverged at t = {:.4f} s: the state of link '{}' became non-finite "
        "(NaN/inf); try a smaller simulation.time_step or softer servo gains",
        p.source_file, st.getTime(), link));
  }
  if (!fast) return;
  std::vector<Vec2> lin;
  std::vector<double> ang;
  link_velocities(model, st, lin, ang);
  for (size_t i = 0; i < lin.size(); ++i) {
    double speed = norm(lin[i]) + std::abs(ang[i]) * 0.5 * p.links[i].length;
    if (speed > vmax)
      throw SimulationDiverged(
          fmt::format("{}: simulation diverged at t = {:.4f} s: link '{}' reached {:.3g} m/s "
                      "(simulation.max_speed = {} m/s); try a smaller simulation.time_step or "
                      "softer servo gains",
                      p.source_file, st.getTime(), p.links[i].name, speed, vmax));
  }
  // World objects: their Planar (omega, vx, vy), the farthest part's reach.
  const SimModelImpl& m = model.impl();
  for (int k = 0; k < model.object_count(); ++k) {
    const int body = model.link_count() + k;
    const int r = m.root_u[body];
    const double speed =
        std::hypot(u[r + 1], u[r + 2]) + std::abs(u[r]) * model.collision_world().bound[body];
    if (speed > vmax)
      throw SimulationDiverged(
          fmt::format("{}: simulation diverged at t = {:.4f} s: object '{}' reached {:.3g} m/s "
                      "(simulation.max_speed = {} m/s); "
                      "try a smaller simulation.time_step or a heavier object",
                      p.source_file, st.getTime(), p.world.objects[k].name, speed, vmax));
  }
}

}  // namespace squama
