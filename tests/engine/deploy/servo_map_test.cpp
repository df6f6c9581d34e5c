#include "engine/deploy/servo_map.h"

#include <catch2/catch.hpp>

#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "test_paths.h"

using namespace squama;

namespace {

Project snake() {
  static const ScaleLibrary lib = ScaleLibrary::load(test::source_dir() / "scales");
  return read_project(test::data_path("deploy/calibrated_snake.toml").string(), lib);
}

}  // namespace

TEST_CASE(
    "servo map: one calibration per joint, in joint order, with its id, direction, trim and rest") {
  const std::vector<lx16a::ServoCalibration> s = servo_map(snake());
  REQUIRE(s.size() == 3);
  CHECK(s[0].id == 3);
  CHECK(s[1].id == 7);
  CHECK(s[2].id == 9);
  CHECK(s[0].direction == 1);
  CHECK(s[1].direction == -1);
  CHECK(s[1].centre_offset == 12);
  CHECK(s[1].rest == Approx(deg_to_rad(10)));
  CHECK(s[1].lower == Approx(deg_to_rad(-60)));
  CHECK(s[1].upper == Approx(deg_to_rad(45)));
  // Limits beyond the servo's +-120 deg reach clamp to its 0..1000 positions.
  CHECK(s[2].min_position == lx16a::kPositionMin);
  CHECK(s[2].max_position == lx16a::kPositionMax);
  // Tighter limits give a narrower position window.
  CHECK(s[1].max_position - s[1].min_position < lx16a::kPositionMax - lx16a::kPositionMin);
}

TEST_CASE("servo map: limits that leave no servo position are a user error naming the joint") {
  Project p = snake();
  p.joints[2].lower = deg_to_rad(130);
  p.joints[2].upper = deg_to_rad(150);
  CHECK_THAT(test::error_of([&] { servo_map(p); }), Catch::Contains("j3"));
}
