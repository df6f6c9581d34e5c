// Object delivery through the real binary: `squama codesign` and `squama
// eval` take a delivery project unchanged; deploy refuses its policy.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/io/csv_table.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using squama::read_file;
using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

TEST_CASE("delivery cli: codesign and eval run a delivery project and report its metrics") {
  const fs::path dir = squama::test::temp_dir("delivery_cli");
  const std::string cube = shell_arg(squama::test::project_path("robot_s_push_cube.toml"));
  auto r = run_squama("codesign " + cube +
                      " --designs 2 --ppo-iterations 1 --eval-episodes 2 --workers 2 --seed 3 --out " +
                      shell_arg(dir / "c"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const squama::CsvTable h = squama::read_csv((dir / "c" / "design_history.csv").string());
  CHECK(h.rows.size() == 2);
  CHECK(h.column("success_rate") >= 0);
  CHECK(h.column("time_to_deliver_s") >= 0);
  CHECK(h.column("final_distance_m") >= 0);
  const nlohmann::json best = nlohmann::json::parse(read_file(dir / "c" / "best_design.json"));
  CHECK(best["eval"].contains("success_rate"));
  r = run_squama("eval " + cube + " --policy " + shell_arg(dir / "c" / "policy.json") + " --design " +
                 shell_arg(dir / "c" / "best_design.json") + " --episodes 2 --seed 7 --out " +
                 shell_arg(dir / "e"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("success_rate"));
  const squama::CsvTable t = squama::read_csv((dir / "e" / "trajectory.csv").string());
  CHECK(t.column("object_x") >= 0);
  CHECK(t.column("zone_x") >= 0);
  const nlohmann::json e = nlohmann::json::parse(read_file(dir / "e" / "eval.json"));
  CHECK(e["episodes"] == 2);
  CHECK(e["time_to_deliver_s"].get<double>() <= 32.0);
  r = run_squama("deploy " + cube + " --policy " + shell_arg(dir / "c" / "policy.json") + " --out " +
                 shell_arg(dir / "d"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("delivery policy"));
  CHECK_FALSE(fs::exists(dir / "d"));
}
