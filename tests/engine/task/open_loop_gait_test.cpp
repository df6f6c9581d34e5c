#include "engine/task/open_loop_gait.h"

#include <catch2/catch.hpp>

#include "engine/util/angles.h"
#include "engine/util/check.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("open loop gait: a square wave is +A on the first half period and -A on the second") {
  GaitWave w;
  w.wave = Wave::square;
  w.amplitude = deg_to_rad(90);
  w.frequency = 2.0;
  CHECK(wave_value(w, 0.0) == w.amplitude);  // +1 at 0
  CHECK(wave_value(w, 0.2499) == w.amplitude);
  CHECK(wave_value(w, 0.25) == -w.amplitude);  // the edge belongs to the second half
  CHECK(wave_value(w, 0.4999) == -w.amplitude);
  CHECK(wave_value(w, 0.5) == w.amplitude);
  w.phase = kPi;  // half a period later
  CHECK(wave_value(w, 0.0) == -w.amplitude);
  w.offset = 0.1;
  CHECK(wave_value(w, 0.3) == Approx(0.1 + w.amplitude));
}

TEST_CASE("open loop gait: a sine wave follows offset + A sin(2 pi f t + phase)") {
  GaitWave w;
  w.wave = Wave::sine;
  w.amplitude = 0.5;
  w.frequency = 1.5;
  w.phase = 0.3;
  w.offset = -0.2;
  for (double t : {0.0, 0.1, 0.37, 2.0})
    CHECK(wave_value(w, t) == Approx(-0.2 + 0.5 * std::sin(2 * kPi * 1.5 * t + 0.3)));
}

TEST_CASE("open loop gait: references start from the rest angle and clamp to the joint limits") {
  Project p = test::shipped_project("three_link_square_rearward.toml");
  REQUIRE(p.joints.size() == 2);
  p.joints[1].rest_angle = 0.25;
  p.joints[0].upper = deg_to_rad(45);
  p.task.gait.resize(1);  // only joint 0 moves
  p.task.gait[0].joint = 0;
  std::vector<double> q(p.joints.size());
  gait_references(p, 0.0, q);
  CHECK(q[0] == deg_to_rad(45));  // +90 deg clamped
  CHECK(q[1] == 0.25);            // no wave: holds its rest angle
  std::vector<double> wrong(3);
  CHECK_THROWS_AS(gait_references(p, 0.0, wrong), InternalError);
}
