#include "engine/problem/maze_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/model/rest_pose.h"
#include "engine/util/user_error.h"

namespace squama {

MazeRoute maze_route(const Project& p) {
  const WallGrid& grid = p.world.grid;
  if (grid.empty())
    throw_user_error(p.source_file, p.world.line, "world.grid",
                     "a maze needs a [world.grid] with a start 'S' and an exit 'E'");
  const std::optional<GridCell> start = find_cell(grid, 'S'), exit = find_cell(grid, 'E');
  if (!start || !exit)
    throw_user_error(p.source_file, grid.line, "world.grid.rows",
                     fmt::format("a maze marks its start 'S' and its exit 'E'; this grid has {}",
                                 !start && !exit ? "neither" : !start ? "no 'S'" : "no 'E'"));
  const Vec2 centre = grid.cell_center(start->row, start->column);
  const Vec2 head = rest_poses(p)[0].origin();
  if (cell_at(grid, head) != start)
    throw_user_error(
        p.source_file, p.initial.all.line, "initial.position",
        fmt::format("the head link starts at ({:.3f}, {:.3f}) m, outside the start cell 'S' "
                    "(row {}, column {}, centre ({:.3f}, {:.3f}) m); move the robot there",
                    head.x, head.y, start->row, start->column, centre.x, centre.y));
  std::optional<MazeRoute> route = project_route(p);
  if (!route)  // the reader rejects such grids; kept for edited projects
    throw_user_error(p.source_file, grid.line, "world.grid.rows",
                     "has no path of free cells from 'S' to 'E'");
  return *route;
}

MazeResult run_maze(const NavigationProblem& problem, const MazeRoute& route,
                    const ActionRule& rule, std::uint64_t seed, const MazeObserver& observer,
                    double sample_period) {
  std::unique_ptr<Environment> owned = problem.make_env();
  auto& nav = static_cast<PointNavigation&>(*owned);
  nav.set_route(route.waypoints);
  Rng rng(seed);
  nav.reset(rng);
  MazeResult r;
  r.path_length_m = route.length;
  r.waypoints_total = static_cast<int>(route.waypoints.size());
  // Samples: after the reset, every sample_steps physics steps, and the end.
  // One due at the end of a control period waits for finish_step, so it
  // sees that step's arrival.
  double sampled_at = nav.simulator().time();
  auto sample = [&] {
    if (!observer) return;
    observer(nav);
    sampled_at = nav.simulator().time();
  };
  sample();

  const double h = problem.project.sim.time_step;
  const int max_steps =
      std::max(1, int(std::lround(problem.project.task.episode_seconds / nav.control_period())));
  const int links = problem.model->link_count();
  const int quiet = std::max(1, int(std::lround(0.05 / h)));  // 50 ms free between touches
  const long sample_steps = std::max(1L, std::lround(sample_period / h));
  long physics_steps = 0;
  std::vector<int> free_steps(links, quiet);
  std::vector<char> pressing(links);
  std::vector<BodyContactForce> contacts;
  std::vector<double> obs(nav.observation_size()), action(nav.action_size());
  Vec2 head = nav.head();
  for (int step = 0; step < max_steps && !nav.route_done(); ++step) {
    nav.observe(obs.data());
    rule(obs.data(), action.data());
    nav.begin_step(action.data());
    try {
      for (int k = 0; k < nav.steps_per_control(); ++k) {
        nav.advance();
        if (++physics_steps % sample_steps == 0 && k + 1 < nav.steps_per_control()) sample();
        nav.simulator().body_contacts(contacts);
        std::fill(pressing.begin(), pressing.end(), 0);
        for (const BodyContactForce& c : contacts) {
          if (c.contact.b >= 0 || c.contact.a >= links || !(c.fn > 0)) continue;
          pressing[c.contact.a] = 1;
          r.deepest_wall_overlap_m = std::max(r.deepest_wall_overlap_m, -c.contact.separation);
        }
        bool any = false;
        for (int l = 0; l < links; ++l) {
          if (pressing[l]) {
            if (free_steps[l] >= quiet) ++r.wall_contacts;
            free_steps[l] = 0;
            any = true;
          } else {
            ++free_steps[l];
          }
        }
        if (any) r.wall_contact_time_s += h;
      }
    } catch (const SimulationDiverged&) {
      r.diverged = true;
      break;
    }
    nav.finish_step(rng);
    ++r.control_steps;
    if (physics_steps % sample_steps == 0) sample();
    const Vec2 now = nav.head();
    r.travelled_m += norm(now - head);
    head = now;
  }
  if (nav.simulator().time() > sampled_at) sample();
  r.reached_exit = nav.route_done();
  r.waypoints_reached = nav.waypoints_reached();
  r.time_s = nav.simulator().time();
  return r;
}

MazeTrajectory::MazeTrajectory(const Project& p) {
  csv = "t,target_x,target_y,waypoints_reached";
  for (const Link& l : p.links) csv += fmt::format(",{0}_x,{0}_y,{0}_theta", l.name);
  for (const Joint& j : p.joints) csv += "," + j.name + "_rad";
  csv += "\n";
}

void MazeTrajectory::record(const PointNavigation& env) {
  env.simulator().link_poses(poses_);
  env.simulator().joint_angles(q_);
  csv += fmt::format("{:.4f},{:.6f},{:.6f},{}", env.simulator().time(), env.target().x,
                     env.target().y, env.waypoints_reached());
  for (const LinkPose& l : poses_) csv += fmt::format(",{:.6f},{:.6f},{:.6f}", l.x, l.y, l.theta);
  for (double v : q_) csv += fmt::format(",{:.6f}", v);
  csv += "\n";
}

nlohmann::json maze_json(const MazeResult& r, const MazeRoute& route) {
  nlohmann::json j;
  j["reached_exit"] = r.reached_exit;
  j["time_s"] = r.time_s;
  j["path_length_m"] = r.path_length_m;
  j["travelled_m"] = r.travelled_m;
  j["waypoints_reached"] = r.waypoints_reached;
  j["waypoints_total"] = r.waypoints_total;
  j["wall_contacts"] = r.wall_contacts;
  j["wall_contact_time_s"] = r.wall_contact_time_s;
  j["deepest_wall_overlap_mm"] = 1e3 * r.deepest_wall_overlap_m;
  j["diverged"] = r.diverged;
  j["control_steps"] = r.control_steps;
  j["waypoint_spacing_m"] = route.spacing;
  nlohmann::json cells = nlohmann::json::array(), points = nlohmann::json::array();
  for (const GridCell& c : route.cells) cells.push_back({c.row, c.column});
  for (const Vec2& w : route.waypoints) points.push_back({w.x, w.y});
  j["route_cells"] = cells;
  j["waypoints"] = points;
  return j;
}

}  // namespace squama
