// The open-loop schedule samples one common period of the gait into servo frames.
#include "engine/deploy/gait_schedule.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "engine/deploy/servo_map.h"
#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"
#include "test_paths.h"

using namespace squama;

namespace {
Project load(const std::string& path) {
  static ScaleLibrary lib = ScaleLibrary::load(test::source_dir() / "scales");
  return read_project(path, lib);
}
Project rearward() { return load(test::project_path("three_link_square_rearward.toml").string()); }
}  // namespace

TEST_CASE("gait schedule: a 2 Hz square wave at 50 Hz is 25 frames of 20 ms that flip at 0.25 s") {
  Project p = rearward();
  GaitSchedule s = make_gait_schedule(p, servo_map(p), 50.0);
  CHECK(s.period == Approx(0.5).epsilon(1e-12));
  CHECK(s.frames == 25);
  CHECK(s.interval == Approx(0.02).epsilon(1e-12));
  CHECK(s.move_time_ms == 20);
  // +-90 deg -> 500 +- 375; the waist runs in antiphase.
  CHECK(s.position[0] == std::vector<int>{875, 125});
  CHECK(s.position[12] == std::vector<int>{875, 125});  // t = 0.24 s
  CHECK(s.position[13] == std::vector<int>{125, 875});  // t = 0.26 s
  CHECK(s.position[24] == std::vector<int>{125, 875});
  CHECK(s.target[0][0] == Approx(deg_to_rad(90)).margin(1e-12));
}

TEST_CASE("gait schedule: waves at 1 and 2 Hz share a 1 s period and limits clip the targets") {
  Project p = load(test::data_path("deploy/calibrated_snake.toml").string());
  auto servos = servo_map(p);
  GaitSchedule s = make_gait_schedule(p, servos, 50.0);
  CHECK(s.period == Approx(1.0).epsilon(1e-12));
  CHECK(s.frames == 50);
  // j1: 45 sin(2 pi t) at t = 0.02 -> 5.640 deg -> 500 + 23.5 = 523.5 -> 523 or 524 (round half up).
  CHECK(s.target[1][0] == Approx(deg_to_rad(45 * std::sin(2 * kPi * 0.02))).margin(1e-12));
  CHECK(s.position[1][0] == 524 - (lx16a::position_exact(servos[0], s.target[1][0]) < 523.5));
  // j2: rest 10 + 90 clipped at 45 deg; reversed with offset 12: 512 - 145.8 -> inward 367.
  CHECK(s.target[0][1] == Approx(deg_to_rad(45)).margin(1e-12));
  CHECK(s.position[0][1] == 367);
  // j3: 140 sin(45 deg) = 98.99 deg -> 912; later beyond +120 deg -> 1000.
  CHECK(s.position[0][2] == 912);
  CHECK(s.position[1][2] == 1000);
  std::string csv = schedule_csv(s, servos);
  CHECK(csv.rfind("time_s,servo_id,target_deg,position,move_time_ms\n0.000000,3,0.000,500,20\n", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 50 * 3);
}

TEST_CASE("gait schedule: the frame interval divides the period exactly") {
  Project p = rearward();
  GaitSchedule s = make_gait_schedule(p, servo_map(p), 33.0);  // 16.5 frames -> 17
  CHECK(s.frames == 17);
  CHECK(s.interval * s.frames == Approx(0.5).epsilon(1e-12));
  CHECK(s.move_time_ms == 29);
}

TEST_CASE("gait schedule: bad rates, incommensurate waves and non-gait tasks are user errors") {
  Project p = rearward();
  auto servos = servo_map(p);
  CHECK_THROWS_WITH(make_gait_schedule(p, servos, 7.0), Catch::Contains("at least 8 Hz"));
  // 2 servos x 10 bytes x 10 bits at 0.8 x 115200 baud: at most 460 Hz.
  CHECK_THROWS_WITH(make_gait_schedule(p, servos, 500.0), Catch::Contains("at most 460 Hz"));
  Project q = p;
  q.task.gait[1].frequency = 2.0 * std::sqrt(2.0);
  CHECK_THROWS_WITH(make_gait_schedule(q, servos, 50.0), Catch::Contains("share no period"));
  Project r = p;
  r.task.type = TaskType::point_navigation;
  CHECK_THROWS_AS(make_gait_schedule(r, servos, 50.0), UserError);
}
