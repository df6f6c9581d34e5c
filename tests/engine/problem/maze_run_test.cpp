#include <catch2/catch.hpp>

#include "engine/io/data_dir.h"
#include "engine/problem/maze_run.h"
#include "test_paths.h"

using namespace squama;

namespace {

const ScaleLibrary& scales() {
  static ScaleLibrary s = ScaleLibrary::load(default_scales_dir());
  return s;
}

NavigationProblem maze(const std::string& design = "") {
  return load_navigation_problem(test::project_path("robot_i_maze.toml").string(), design, scales());
}

NavigationProblem with(Project p) { return navigation_problem(std::move(p), scales()); }

}  // namespace

TEST_CASE("maze run: a maze needs a grid with a path, and the robot in its start cell") {
  NavigationProblem p = maze();
  CHECK_NOTHROW(maze_route(p.project));
  Project moved = p.project;
  moved.initial.all.position = {0.5, 0.0};  // the next cell
  CHECK_THAT(test::error_of([&] { maze_route(moved); }),
             Catch::Contains("robot_i_maze.toml") && Catch::Contains("initial.position") &&
                 Catch::Contains("outside the start cell 'S' (row 1, column 2"));
  Project bare = p.project;
  bare.world.grid = WallGrid{};
  CHECK_THAT(test::error_of([&] { maze_route(bare); }), Catch::Contains("world.grid"));
  Project no_exit = p.project;
  no_exit.world.grid.rows[5] = "#.....#";
  CHECK_THAT(test::error_of([&] { maze_route(no_exit); }),
             Catch::Contains("world.grid.rows") && Catch::Contains("no 'E'"));
}

TEST_CASE("maze run: waypoints are taken in order and the run ends at the last one") {
  // Two waypoints inside the arrival radius of the start: the first step
  // reaches one, the second the other, and the route is done.
  NavigationProblem p = maze();
  MazeRoute route = maze_route(p.project);
  route.waypoints = {{0.01, 0.0}, {0.02, 0.0}};
  std::vector<Vec2> targets;
  const MazeResult r = run_maze(p, route, zero_actions(), 1, [&](const PointNavigation& env) {
    if (targets.empty() || !(targets.back() == env.target())) targets.push_back(env.target());
  });
  CHECK(r.reached_exit);
  CHECK(r.waypoints_reached == 2);
  CHECK(r.control_steps == 2);
  CHECK(r.time_s == Approx(1.0));
  REQUIRE(targets.size() == 2);
  CHECK(targets[0] == route.waypoints[0]);
  CHECK(targets[1] == route.waypoints[1]);
}

TEST_CASE("maze run: a robot that does not move reaches no waypoint within the time limit") {
  NavigationProblem p = maze();
  p.project.task.episode_seconds = 20.0;
  p = with(p.project);
  const MazeRoute route = maze_route(p.project);
  const MazeResult r = run_maze(p, route, zero_actions(), 1);
  CHECK_FALSE(r.reached_exit);
  CHECK(r.waypoints_reached == 0);
  CHECK(r.waypoints_total == 20);
  CHECK(r.time_s == Approx(20.0));
  CHECK(r.wall_contacts == 0);
  CHECK(r.travelled_m < 1e-3);
}

TEST_CASE("maze run: a robot thrown at a wall touches it, stops on its side, and its touches are "
          "counted") {
  NavigationProblem p = maze();
  p.project.task.episode_seconds = 3.0;
  p.project.initial.all.velocity = {0.0, 4.0};  // the corridor's wall is 0.275 m above the links
  p = with(p.project);
  const MazeRoute route = maze_route(p.project);
  double highest = -1.0;
  const MazeResult r = run_maze(p, route, zero_actions(), 1, [&](const PointNavigation& env) {
    std::vector<LinkPose> poses;
    env.simulator().link_poses(poses);
    for (const LinkPose& l : poses) highest = std::max(highest, l.y);
  });
  CHECK(r.wall_contacts >= 1);
  CHECK(r.wall_contacts <= 10);  // every link, a rebound each at most
  CHECK(r.wall_contact_time_s > 0.0);
  CHECK(r.deepest_wall_overlap_m < 0.005);
  CHECK(highest < 0.3 - 0.025 + 0.005);  // below the wall's face, less its half width
  CHECK(highest > 0.27);                 // it did get there
  CHECK_FALSE(r.diverged);
}
