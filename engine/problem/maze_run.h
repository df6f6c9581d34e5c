// The maze (paper Sec. 8.1, Fig. 7): a point-navigation controller, trained
// on open ground and not retrained, follows the waypoints of a breadth-first
// route through a wall grid (engine/model/maze_route.h) from 'S' to 'E'.
// Walls collide with the links. The waypoints are spaced by the project's
// task.target_distance (0: one body length), a waypoint counts as reached
// within task.arrival_radius of the head link's centre, and the run lasts at
// most task.episode_seconds.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "engine/model/maze_route.h"
#include "engine/problem/navigation_problem.h"

namespace squama {

// The route of `project`'s [world.grid]. Throws UserError naming the file
// and field when the grid is missing, has no 'S' or 'E' or no path, or the
// robot's head does not start in the 'S' cell.
MazeRoute maze_route(const Project& project);

struct MazeResult {
  bool reached_exit = false;
  bool diverged = false;
  double time_s = 0.0;              // to the exit, or the whole run
  double path_length_m = 0.0;       // the route's length (MazeRoute::length)
  double travelled_m = 0.0;         // the head's path, sampled per control step
  int waypoints_reached = 0;
  int waypoints_total = 0;
  int wall_contacts = 0;            // touches: a link presses on a wall after >= 50 ms free
  double wall_contact_time_s = 0.0;  // physics time with some link pressing on a wall
  double deepest_wall_overlap_m = 0.0;
  int control_steps = 0;
};

// Called after the reset and then every `sample_period` seconds of
// simulated time (rounded to physics steps).
using MazeObserver = std::function<void(const PointNavigation& env)>;

// Runs `rule` through the maze on `problem`'s robot (its design applied).
// The seed only feeds the environment's generator (a route draws nothing).
MazeResult run_maze(const NavigationProblem& problem, const MazeRoute& route,
                    const ActionRule& rule, std::uint64_t seed,
                    const MazeObserver& observer = nullptr, double sample_period = 0.05);

// trajectory.csv of a maze run, one row per sample:
//   t, target_x, target_y, waypoints_reached, <link>_x, <link>_y, <link>_theta...,
//   <joint>_rad...
// (the first link is the head; squama render reads the link columns).
struct MazeTrajectory {
  std::string csv;
  explicit MazeTrajectory(const Project& project);
  void record(const PointNavigation& env);

 private:
  std::vector<LinkPose> poses_;
  std::vector<double> q_;
};

// maze.json: the result, the route (cells, waypoints) and the settings.
nlohmann::json maze_json(const MazeResult& result, const MazeRoute& route);

}  // namespace squama
