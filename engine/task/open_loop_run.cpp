#include "engine/task/open_loop_run.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "engine/task/open_loop_gait.h"
#include "engine/util/angles.h"

namespace squama {

double body_heading(const Project& p, const std::vector<LinkPose>& links) {
  double c = 0.0, s = 0.0;
  for (size_t i = 0; i < links.size(); ++i) {
    c += p.links[i].mass * std::cos(links[i].theta);
    s += p.links[i].mass * std::sin(links[i].theta);
  }
  return std::atan2(s, c);
}

namespace {

TrajectorySample sample(const Simulator& sim, double previous_heading, bool first) {
  TrajectorySample out;
  out.t = sim.time();
  sim.link_poses(out.links);
  sim.object_poses(out.objects);
  sim.joint_angles(out.joint_angles);
  const Project& p = sim.model().project();
  double mass = 0.0;
  for (size_t i = 0; i < out.links.size(); ++i) {
    out.com = out.com + p.links[i].mass * Vec2{out.links[i].x, out.links[i].y};
    mass += p.links[i].mass;
  }
  out.com = (1.0 / mass) * out.com;
  double h = body_heading(p, out.links);
  out.heading = first ? h : previous_heading + wrap_pi(h - previous_heading);
  return out;
}

}  // namespace

OpenLoopRun run_open_loop(Simulator& sim, double seconds, double sample_period) {
  const Project& p = sim.model().project();
  const double h = p.sim.time_step;
  const long total = std::lround(seconds / h);
  const long every = sample_period > 0 ? std::max(1L, std::lround(sample_period / h)) : total;
  OpenLoopRun run;
  sim.reset();
  std::vector<double> targets(p.joints.size());
  auto wall0 = std::chrono::steady_clock::now();
  run.samples.push_back(sample(sim, 0.0, true));
  // Path length and heading are tracked at the sampling rate, but at least
  // every 10 ms so that they do not depend on the output rate.
  const long track_every = std::max(1L, std::min(every, std::lround(0.01 / h)));
  TrajectorySample last = run.samples.back();
  double path = 0.0;
  for (long k = 0; k < total; ++k) {
    // Open-loop references are continuous in time: command them every step.
    if (p.task.type == TaskType::open_loop) {
      gait_references(p, sim.time(), targets);
      sim.set_targets(targets);
    }
    sim.step();
    bool record = (k + 1) % every == 0 || k + 1 == total;
    if (record || (k + 1) % track_every == 0) {
      TrajectorySample s = sample(sim, last.heading, false);
      path += norm(s.com - last.com);
      last = s;
      if (record) run.samples.push_back(std::move(s));
    }
  }
  RunSummary& r = run.summary;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const TrajectorySample& a = run.samples.front();
  const TrajectorySample& b = run.samples.back();
  r.initial_com = a.com;
  r.final_com = b.com;
  r.com_displacement = norm(b.com - a.com);
  r.com_path_length = path;
  r.forward_distance = dot(b.com - a.com, {std::cos(a.heading), std::sin(a.heading)});
  r.heading_change = b.heading - a.heading;
  r.heading_dot = std::cos(r.heading_change);
  r.sim_steps = sim.steps_taken();
  r.sim_seconds = sim.time();
  return run;
}

std::string trajectory_csv(const Project& p, const std::vector<TrajectorySample>& samples) {
  std::string out = "t,com_x,com_y,heading_rad";
  for (const Joint& j : p.joints) out += "," + j.name + "_rad";
  for (const Link& l : p.links) out += fmt::format(",{0}_x,{0}_y,{0}_theta", l.name);
  for (const WorldObject& o : p.world.objects) out += fmt::format(",{0}_x,{0}_y,{0}_theta", o.name);
  out += "\n";
  for (const TrajectorySample& s : samples) {
    out += fmt::format("{:.4f},{:.6f},{:.6f},{:.6f}", s.t, s.com.x, s.com.y, s.heading);
    for (double q : s.joint_angles) out += fmt::format(",{:.6f}", q);
    for (const LinkPose& l : s.links) out += fmt::format(",{:.6f},{:.6f},{:.6f}", l.x, l.y, l.theta);
    for (const LinkPose& o : s.objects) out += fmt::format(",{:.6f},{:.6f},{:.6f}", o.x, o.y, o.theta);
    out += "\n";
  }
  return out;
}

nlohmann::json summary_json(const RunSummary& r) {
  return {{"com_displacement_m", r.com_displacement},
          {"com_path_length_m", r.com_path_length},
          {"forward_distance_m", r.forward_distance},
          {"heading_change_deg", rad_to_deg(r.heading_change)},
          {"heading_dot", r.heading_dot},
          {"initial_com", {r.initial_com.x, r.initial_com.y}},
          {"final_com", {r.final_com.x, r.final_com.y}},
          {"sim_steps", r.sim_steps},
          {"sim_seconds", r.sim_seconds},
          {"wall_seconds", r.wall_seconds}};
}

}  // namespace squama
