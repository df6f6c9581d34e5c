// `squama maze PROJECT --policy FILE [--design FILE] --out DIR`: the paper's
// maze (Sec. 8.1, Fig. 7). A point-navigation policy follows the BFS route of
// the project's [world.grid] from 'S' to 'E'; writes maze.json,
// trajectory.csv and project.toml (render it with `squama render DIR --view
// simulation`).
#include <fmt/format.h>

#include "app/commands.h"
#include "app/engine_option.h"
#include "engine/io/data_dir.h"
#include "engine/parsing/project_writer.h"
#include "engine/problem/maze_run.h"
#include "engine/util/atomic_file.h"

namespace squama::app {

void add_maze_command(CLI::App& app) {
  struct Options {
    std::string project, design, policy, out, scales_dir, engine;
    std::uint64_t seed = 1;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "maze", "Follow a maze's BFS route with a point-navigation policy; write maze.json and "
              "trajectory.csv");
  cmd->add_option("project", opt->project,
                  "Project TOML file with a [world.grid] marking 'S' and 'E' and a "
                  "point_navigation task")
      ->required();
  cmd->add_option("--policy", opt->policy, "policy.json from squama train or codesign")
      ->required();
  cmd->add_option("--design", opt->design, "Design JSON (default: the project's)");
  cmd->add_option("--seed", opt->seed, "Seed (the route itself draws nothing)")
      ->capture_default_str();
  cmd->add_option("--out", opt->out, "Output directory")->transform(output_path())->required();
  cmd->add_option("--scales", opt->scales_dir, "Scale library directory");
  add_engine_option(cmd, opt->engine);
  cmd->callback([opt] {
    ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(opt->scales_dir));
    NavigationProblem p = load_navigation_problem(opt->project, opt->design, scales, engine_option(opt->engine));
    const MazeRoute route = maze_route(p.project);
    const ActionRule rule = navigation_policy_rule(load_policy(opt->policy), p.project, opt->policy);
    fmt::print(stderr, "maze {}: {} waypoints, {:.2f} m route, at most {:.0f} s\n", opt->project,
               route.waypoints.size(), route.length, p.project.task.episode_seconds);
    MazeTrajectory traj(p.project);
    int reported = 0;
    const MazeResult r = run_maze(p, route, rule, opt->seed, [&](const PointNavigation& env) {
      traj.record(env);
      if (env.waypoints_reached() > reported) {
        reported = env.waypoints_reached();
        fmt::print(stderr, "  waypoint {}/{} at t = {:.1f} s\n", reported, route.waypoints.size(),
                   env.simulator().time());
      }
    });
    nlohmann::json j = maze_json(r, route);
    j["project"] = opt->project;
    j["policy"] = opt->policy;
    j["design"] = opt->design;
    j["seed"] = opt->seed;
    write_file_atomic(opt->out + "/trajectory.csv", traj.csv);
    write_project(p.project, opt->out + "/project.toml");
    write_file_atomic(opt->out + "/maze.json", j.dump(2) + "\n");
    fmt::print("{} in {:.1f} s: {}/{} waypoints, {:.2f} m travelled on a {:.2f} m route, {} wall "
               "touches{}\n",
               r.reached_exit ? "reached the exit" : "did not reach the exit", r.time_s,
               r.waypoints_reached, r.waypoints_total, r.travelled_m, r.path_length_m,
               r.wall_contacts, r.diverged ? " (the simulation diverged)" : "");
    fmt::print("wrote {}/maze.json, trajectory.csv, project.toml\n", opt->out);
  });
}

}  // namespace squama::app
