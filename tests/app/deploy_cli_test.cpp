// `squama deploy` writes a complete bundle, or nothing, and exits 2 on user errors.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/util/atomic_file.h"
#include "test_paths.h"

using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

namespace {
std::string snake() {
  return shell_arg(squama::test::data_path("deploy/calibrated_snake.toml"));
}
}  // namespace

TEST_CASE("deploy cli: an open-loop bundle has manifest, schedule and runner with the servo map") {
  fs::path out = squama::test::temp_dir("deploy_cli_open") / "bundle";
  auto design = squama::test::temp_dir("deploy_cli_design") / "design.json";
  squama::write_file_atomic(design, R"({"orientation_deg": [10, 20, 30, -40]})");
  auto r = run_squama("deploy " + snake() + " --design " + shell_arg(design) + " --out " +
                      shell_arg(out));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::exists(out / "schedule.csv"));
  CHECK(fs::exists(out / "run.py"));
  auto m = nlohmann::json::parse(squama::read_file(out / "manifest.json"));
  CHECK(m["mode"] == "open_loop");
  CHECK(m["bus"]["baud"] == 115200);
  CHECK(m["design"]["orientation_deg"] == nlohmann::json::array({10.0, 20.0, 30.0, 320.0}));
  const auto& j2 = m["servos"][1];
  CHECK(j2["bus_id"] == 7);
  CHECK(j2["direction"] == -1);
  CHECK(j2["centre_offset"] == 12);
  CHECK(j2["limits_deg"] == nlohmann::json::array({-60.0, 45.0}));
  CHECK(j2["limits_position"] == nlohmann::json::array({367, 803}));
  CHECK(m["schedule"]["frames_per_period"] == 50);
  CHECK(m["control_rate_hz"] == 2.0);
}

TEST_CASE("deploy cli: errors exit 2 and leave an existing bundle untouched") {
  fs::path out = squama::test::temp_dir("deploy_cli_fail") / "bundle";
  REQUIRE(run_squama("deploy " + snake() + " --out " + shell_arg(out)).exit_code == 0);
  std::string before = squama::read_file(out / "manifest.json");
  auto bad_design =
      run_squama("deploy " + snake() + " --design /nonexistent/d.json --out " + shell_arg(out));
  CHECK(bad_design.exit_code == 2);
  CHECK(bad_design.output.find("/nonexistent/d.json: no such file") != std::string::npos);
  auto bad_rate = run_squama("deploy " + snake() + " --rate 3 --out " + shell_arg(out));
  CHECK(bad_rate.exit_code == 2);
  CHECK(squama::read_file(out / "manifest.json") == before);
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    CHECK(e.path().filename() == "bundle");  // no staging leftovers
}

TEST_CASE(
    "deploy cli: a non-bundle directory is not replaced and a policy makes a closed-loop bundle") {
  fs::path dir = squama::test::temp_dir("deploy_cli_other");
  squama::write_file_atomic(dir / "notes.txt", "mine");
  auto r = run_squama("deploy " + snake() + " --out " + shell_arg(dir));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("not a squama bundle") != std::string::npos);
  CHECK(fs::exists(dir / "notes.txt"));
  fs::path out = squama::test::temp_dir("deploy_cli_closed") / "bundle";
  auto c = run_squama("deploy " + snake() + " --policy " +
                      shell_arg(squama::test::data_path("deploy/policy_tiny.json")) + " --out " +
                      shell_arg(out));
  INFO(c.output);
  REQUIRE(c.exit_code == 0);
  auto m = nlohmann::json::parse(squama::read_file(out / "manifest.json"));
  CHECK(m["mode"] == "closed_loop");
  CHECK(m["observation"][2]["name"] == "joint_angle_rad");
  CHECK(fs::exists(out / "policy.json"));
  CHECK_FALSE(fs::exists(out / "schedule.csv"));
}
