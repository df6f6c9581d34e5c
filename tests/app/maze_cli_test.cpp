// `squama maze` with the real binary and the shipped policy: the paper's maze
// (Sec. 8.1, Fig. 7) is solved, the files parse and render; bad input exits 2
// with nothing written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/io/csv_table.h"
#include "engine/util/atomic_file.h"
#include "png_probe.h"
#include "test_paths.h"

using squama::read_file;
using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

namespace {
std::string shipped(const std::string& name) {
  return shell_arg(squama::test::project_path("policies/" + name));
}
}  // namespace

// The shipped policy was trained on Simbody and runs the maze there (20/20
// waypoints, 79.0 s, 10 wall touches). On the planar kernel the same policy
// stalls: 15/20 waypoints in 300 s, 7 wall touches (measured 2026-12-21; the
// wall contacts make the run chaotic, see docs/simulation.md). This test had
// not run in CTest before that day: a ';' in its name split it.
TEST_CASE("maze cli: the shipped I-robot policy follows the BFS route to the exit, the run renders") {
  const fs::path dir = squama::test::temp_dir("maze_cli");
  const std::string maze = shell_arg(squama::test::project_path("robot_i_maze.toml"));
  const auto r = run_squama("maze " + maze + " --policy " + shipped("robot_i_nav_policy.json") +
                            " --design " + shipped("robot_i_nav_design.json") +
                            " --engine simbody --out " + shell_arg(dir / "m"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "m" / "maze.json"));
  CHECK(j["reached_exit"].get<bool>());
  CHECK(j["waypoints_reached"] == j["waypoints_total"]);
  CHECK(j["waypoints_total"].get<int>() == 20);
  CHECK(j["path_length_m"].get<double>() == Approx(9.0));
  CHECK(j["time_s"].get<double>() < 300.0);
  CHECK(j["travelled_m"].get<double>() > 9.0 * 0.8);  // it went the whole way round
  CHECK(j["deepest_wall_overlap_mm"].get<double>() < 5.0);
  CHECK_FALSE(j["diverged"].get<bool>());
  const squama::CsvTable t = squama::read_csv((dir / "m" / "trajectory.csv").string());
  CHECK(t.rows.back()[t.column("waypoints_reached")] == 20);
  CHECK(t.rows.back()[t.column("t")] == Approx(j["time_s"].get<double>()).margin(0.05));
  const auto png = run_squama("render " + shell_arg(dir / "m") + " --view simulation --out " +
                              shell_arg(dir / "maze.png"));
  INFO(png.output);
  REQUIRE(png.exit_code == 0);
  CHECK(squama::test::load_png(dir / "maze.png").width == 800);
}

TEST_CASE("maze cli: a robot outside 'S', a project without a maze or another robot's policy "
          "exits 2 and writes nothing") {
  const fs::path dir = squama::test::temp_dir("maze_cli_bad");
  std::string text = read_file(squama::test::project_path("robot_i_maze.toml"));
  const std::string from = "position = [0.0, 0.0]";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), "position = [0.7, 0.0]");
  squama::write_file_atomic(dir / "moved.toml", text);
  const std::string policy = " --policy " + shipped("robot_i_nav_policy.json");
  auto r = run_squama("maze " + shell_arg(dir / "moved.toml") + policy + " --out " +
                      shell_arg(dir / "a"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("moved.toml:") && Catch::Contains("initial.position") &&
                           Catch::Contains("outside the start cell 'S'"));
  CHECK_FALSE(fs::exists(dir / "a"));
  r = run_squama("maze " + shell_arg(squama::test::project_path("robot_i_nav.toml")) + policy +
                 " --out " + shell_arg(dir / "b"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("world.grid"));
  CHECK_FALSE(fs::exists(dir / "b"));
  r = run_squama("maze " + shell_arg(squama::test::project_path("robot_i_maze.toml")) +
                 " --policy " + shell_arg(squama::test::data_path("deploy/policy_tiny.json")) +
                 " --out " + shell_arg(dir / "c"));
  CHECK(r.exit_code == 2);
  CHECK_FALSE(fs::exists(dir / "c"));
}
