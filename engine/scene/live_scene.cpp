#include "engine/scene/live_scene.h"

#include <fmt/format.h>

#include <algorithm>

#include "engine/scene/robot3d_scene.h"
#include "engine/scene/robot_scene.h"

namespace squama::scene {

namespace {
constexpr double kGravity = 9.81;
constexpr int kContactsPerLink = 2;  // planar_contact_points(): two stations per link
}  // namespace

double force_arrow_scale(const Project& p) {
  if (p.links.empty()) return 0.05;
  double length = 0.0, mass = 0.0;
  for (const Link& l : p.links) {
    length += l.length;
    mass += l.mass;
  }
  const double n = static_cast<double>(p.links.size());
  const double weight_per_contact = mass / n * kGravity / kContactsPerLink;
  return weight_per_contact > 0 ? 0.4 * (length / n) / weight_per_contact : 0.05;
}

namespace {

RobotOverlay live_overlay(const Project& p, const LiveFrame& f, const std::vector<Vec2>& com_trace,
                          std::vector<std::vector<Vec2>> object_traces) {
  RobotOverlay overlay;
  overlay.title = fmt::format("{}  t = {:.2f} s", p.name, f.t);
  if (p.task.type == TaskType::point_navigation)
    overlay.title += fmt::format("  targets reached: {}", f.targets_reached);
  // The live view runs on past the episode; eval (and training) stop there,
  // so an arrival after it would not count.
  const double episode = p.task.episode_seconds;
  const bool late_delivery = p.task.type == TaskType::delivery && f.delivered_at > episode + 1e-9;
  if (p.task.type == TaskType::delivery)
    overlay.title += f.delivered_at >= 0 ? fmt::format("  delivered at {:.1f} s", f.delivered_at)
                                         : std::string("  not delivered");
  if (late_delivery) overlay.title += fmt::format(" (after the {:g} s episode)", episode);
  if (is_policy_task(p.task.type) && f.t > episode + 1e-9 && !late_delivery)
    overlay.title += fmt::format("  past the {:g} s episode", episode);
  overlay.object_traces = std::move(object_traces);
  overlay.traces.push_back(com_trace);
  overlay.metres_per_newton = force_arrow_scale(p);
  for (const ContactForce& c : f.forces) overlay.forces.push_back({c.at, c.force});
  overlay.targets = f.targets;
  overlay.objects = f.objects;
  if (p.task.type == TaskType::point_navigation) overlay.target_radius = p.task.arrival_radius;
  if (p.task.type == TaskType::ski) overlay.target_radius = p.task.ski.stop_radius;
  return overlay;
}

}  // namespace

Scene live_frame_scene(const Project& p, const LiveFrame& f, const std::vector<Vec2>& com_trace,
                       std::vector<std::vector<Vec2>> object_traces) {
  return scene_from_poses(p, f.links, live_overlay(p, f, com_trace, std::move(object_traces)));
}

Scene live_frame_scene3d(const Project& p, const LiveFrame& f, const std::vector<Vec2>& com_trace,
                         const OrbitCamera& camera, std::vector<std::vector<Vec2>> object_traces) {
  return robot3d_scene(p, f.bodies, live_overlay(p, f, com_trace, std::move(object_traces)),
                       camera);
}

Scene live_run_scene(const LiveRun& run) {
  return live_frame_scene(run.model().project(), run.current(), run.com_trace(),
                          run.object_traces());
}

Scene live_run_scene3d(const LiveRun& run, const OrbitCamera& camera) {
  return live_frame_scene3d(run.model().project(), run.current(), run.com_trace(), camera,
                            run.object_traces());
}

namespace {

void simulate_with_trace(LiveRun& run, double t, double min_period) {
  const double period = std::max(min_period, t / 2000.0);
  for (double next = run.sim_time() + period; next < t; next += period) run.simulate_to(next);
  run.simulate_to(t);
}

}  // namespace

Scene live_scene_at(LiveRun& run, double t, double min_period) {
  simulate_with_trace(run, t, min_period);
  return live_run_scene(run);
}

Scene live_scene3d_at(LiveRun& run, double t, const OrbitCamera& camera, double min_period) {
  simulate_with_trace(run, t, min_period);
  return live_run_scene3d(run, camera);
}

}  // namespace squama::scene
