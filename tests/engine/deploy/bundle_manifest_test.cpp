#include "engine/deploy/bundle_manifest.h"

#include <catch2/catch.hpp>

#include "engine/deploy/gait_schedule.h"
#include "engine/deploy/servo_map.h"
#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "test_paths.h"

using namespace squama;

namespace {

Project snake() {
  static const ScaleLibrary lib = ScaleLibrary::load(test::source_dir() / "scales");
  return read_project(test::data_path("deploy/calibrated_snake.toml").string(), lib);
}

ManifestInputs inputs(const Project& p) {
  ManifestInputs in;
  in.project = &p;
  in.servos = servo_map(p);
  in.orientation.assign(p.links.size(), 0.0);
  in.orientation[1] = deg_to_rad(120.0);  // 119.99999999999999 after the round trip, shown as 120
  in.design_source = "project";
  return in;
}

}  // namespace

TEST_CASE(
    "bundle manifest: open loop names the robot, links, design in degrees, servos and the "
    "schedule") {
  const Project p = snake();
  ManifestInputs in = inputs(p);
  in.schedule = make_gait_schedule(p, in.servos, 50.0);
  const nlohmann::json m = bundle_manifest(in);
  CHECK(m["format"] == "squama-deploy-1");
  CHECK(m["robot"] == "calibrated_snake");
  CHECK(m["mode"] == "open_loop");
  REQUIRE(m["links"].size() == p.links.size());
  CHECK(m["links"][1]["orientation_deg"] == 120.0);
  CHECK(m["design"]["orientation_deg"][1] == 120.0);
  CHECK(m["design"]["source"] == "project");
  REQUIRE(m["servos"].size() == 3);
  CHECK(m["servos"][1]["joint"] == "j2");
  CHECK(m["servos"][1]["bus_id"] == 7);
  CHECK(m["servos"][1]["centre_position"] == 512);
  CHECK(m["servos"][1]["rest_deg"] == 10.0);
  CHECK(m["servos"][1]["limits_deg"] == nlohmann::json::array({-60.0, 45.0}));
  CHECK(m["bus"]["protocol"] == "lx16a");
  CHECK(m["schedule"]["file"] == "schedule.csv");
  CHECK(m["schedule"]["period_s"] == Approx(1.0));
  CHECK_FALSE(m.contains("policy"));
  CHECK_FALSE(m.contains("observation"));
}

TEST_CASE("bundle manifest: closed loop carries the policy summary and the observation layout") {
  const Project p = snake();
  ManifestInputs in = inputs(p);
  in.policy = nlohmann::json{{"format", "squama-policy-1"}};
  const nlohmann::json m = bundle_manifest(in);
  CHECK(m["mode"] == "closed_loop");
  CHECK(m["policy"]["format"] == "squama-policy-1");
  REQUIRE(m.contains("observation"));
  CHECK_FALSE(m.contains("schedule"));
}
