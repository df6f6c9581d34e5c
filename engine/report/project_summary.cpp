#include "engine/report/project_summary.h"

#include <algorithm>

#include "engine/model/enum_names.h"

#include <fmt/format.h>

#include "engine/model/topology.h"
#include "engine/util/angles.h"

namespace squama {

namespace {

std::string profile_row(const FrictionProfile& p) {
  std::string s;
  for (double m : p) s += fmt::format(" {:5.3f}", m);
  return s;
}

}  // namespace

std::string project_summary(const Project& p, const ScaleLibrary& scales) {
  Topology topo = build_topology(p);
  std::string out;
  out += fmt::format("project  {}{}\n", p.name.empty() ? "(unnamed)" : p.name,
                     p.description.empty() ? "" : " - " + p.description);
  out += fmt::format("file     {}\n", p.source_file);
  out += fmt::format("mode     {}, time step {} s, control {} Hz ({} steps per action)\n",
                     name_of(sim_mode_names(), p.sim.mode), p.sim.time_step, p.sim.control_rate,
                     static_cast<long>(std::lround(1.0 / (p.sim.control_rate * p.sim.time_step))));
  out += fmt::format("engine   {}{}\n", name_of(sim_engine_names(), resolved_engine(p.sim)),
                     p.sim.engine == SimEngine::automatic ? " (automatic for this mode and integrator)"
                                                          : " (set by [simulation] engine)");
  out += fmt::format(
      "robot    {} links, {} joints, {} bodies, {} DOFs ({}), total length {:.3f} m, "
      "body length {:.3f} m (head '{}'), total mass {:.3f} kg\n",
      p.links.size(), p.joints.size(), topo.body_count(),
      planar_dofs(topo, p) + (p.sim.mode == SimMode::contact ? 3 * topo.body_count() : 0),
      p.sim.mode == SimMode::contact ? "3D" : "planar", p.total_length(),
      p.body_length(), p.links.empty() ? "" : p.links[0].name, p.total_mass());
  // Name columns as wide as the longest name, so long names keep the table aligned.
  size_t link_w = 12, scale_w = 14, joint_w = 10;
  for (const Link& l : p.links)
    link_w = std::max(link_w, l.name.size()), scale_w = std::max(scale_w, l.scale.size());
  for (const Joint& j : p.joints) joint_w = std::max(joint_w, j.name.size());
  out += fmt::format("\n  {:<3} {:<{}} {:>8} {:>8} {:>8} {:>8}  {:<{}} {:>10} {:>6} {:>5}\n", "#",
                     "link", link_w, "length_m", "width_m", "height_m", "mass_kg", "scale", scale_w,
                     "orient_deg", "frozen", "body");
  for (size_t i = 0; i < p.links.size(); ++i) {
    const Link& l = p.links[i];
    out += fmt::format(
        "  {:<3} {:<{}} {:>8.4f} {:>8.4f} {:>8.4f} {:>8.4f}  {:<{}} {:>10.1f} {:>6} {:>5}\n", i + 1,
        l.name, link_w, l.length, l.width, l.height, l.mass, l.scale, scale_w,
        rad_to_deg(p.design.orientation[i]), p.design.frozen[i] ? "yes" : "no",
        topo.body_of_link[i] + 1);
  }
  if (!p.joints.empty()) {
    out += fmt::format("\n  {:<3} {:<{}} {:<{}} {:<{}} {:>9} {:>16} {:>5} {:>6} {:>6} {:>7}\n", "#",
                       "joint", joint_w, "parent", link_w, "child", link_w, "rest_deg",
                       "limits_deg", "servo", "kp", "kd", "tau_max");
    for (size_t j = 0; j < p.joints.size(); ++j) {
      const Joint& jt = p.joints[j];
      out += fmt::format(
          "  {:<3} {:<{}} {:<{}} {:<{}} {:>9.1f} {:>16} {:>5} {:>6.3g} {:>6.3g} {:>7.3g}\n", j + 1,
          jt.name, joint_w, p.links[jt.parent].name, link_w, p.links[jt.child].name, link_w,
          rad_to_deg(jt.rest_angle),
          fmt::format("[{:.0f}, {:.0f}]", rad_to_deg(jt.lower), rad_to_deg(jt.upper)), jt.servo_id,
          jt.kp, jt.kd, jt.torque_limit);
    }
  }
  out += fmt::format("\ntask     {}", task_type_name(p.task.type));
  if (p.task.type == TaskType::open_loop)
    out += fmt::format(" ({} gait waves)", p.task.gait.size());
  out += fmt::format("\noptimizer {} (seed {}, budget {} control steps)\n", p.optimizer.method,
                     p.optimizer.seed, p.optimizer.budget_control_steps);
  out += "\nscales used:\n";
  std::vector<std::string> used;
  for (const auto& l : p.links) {
    bool seen = false;
    for (const auto& u : used) seen = seen || u == l.scale;
    if (!seen) used.push_back(l.scale);
  }
  for (const auto& id : used) {
    const ScaleType& s = scales.at(id);
    out += fmt::format("  {:<14} mu  {}\n", id, profile_row(s.mu));
  }
  return out;
}

std::string scale_table(const ScaleLibrary& scales) {
  std::string out = fmt::format("scale library: {}\n\n", scales.dir().string());
  out += fmt::format("{:<14} {:<8} {:<9}", "id", "source", "profile");
  for (int k = 0; k < kProfilePoints; ++k) out += fmt::format(" {:>5}", fmt::format("{}°", 45 * k));
  out += "\n";
  for (const auto& id : scales.ids()) {
    const ScaleType& s = scales.at(id);
    FrictionProfile eff = effective_profile(s.polygon);
    out += fmt::format("{:<14} {:<8} {:<9}{}\n", id, s.provenance, "raw", profile_row(s.mu));
    out += fmt::format("{:<14} {:<8} {:<9}{}", "", "", "effective", profile_row(eff));
    bool redundant = false;
    for (int k = 0; k < kProfilePoints; ++k) redundant = redundant || eff[k] < s.mu[k] - 1e-9;
    out += redundant ? "   (some constraints redundant)\n" : "\n";
    if (!s.description.empty()) out += fmt::format("{:<14} {}\n", "", s.description);
  }
  return out;
}

}  // namespace squama
