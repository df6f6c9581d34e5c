// task/robot_io: the observation blocks every policy task starts with, and
// actions to joint references.
#include "engine/task/robot_io.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace squama;

TEST_CASE(
    "robot io: the design as cosines then sines, the joint angles, and their rates by finite "
    "difference") {
  const double half_pi = 0.5 * std::numbers::pi;
  double obs[8] = {};
  const int n = write_robot_observation({0.0, half_pi}, {0.3, -0.2}, {0.1, -0.2}, 0.5, obs);
  REQUIRE(n == 8);
  CHECK(obs[0] == Approx(1.0));
  CHECK(obs[1] == Approx(0.0).margin(1e-12));
  CHECK(obs[2] == Approx(0.0).margin(1e-12));
  CHECK(obs[3] == Approx(1.0));
  CHECK(obs[4] == 0.3);
  CHECK(obs[5] == -0.2);
  CHECK(obs[6] == Approx(0.4));  // (0.3 - 0.1) / 0.5
  CHECK(obs[7] == 0.0);
}

TEST_CASE(
    "robot io: an action in [-1, 1] spans a joint's limits from their midpoint, clipped beyond") {
  Project p;
  Joint j;
  j.lower = -1.0;
  j.upper = 0.5;
  p.joints = {j, j, j, j};
  const double action[] = {-1.0, 0.0, 1.0, 3.0};
  std::vector<double> q;
  joint_references(p, action, q);
  REQUIRE(q.size() == 4);
  CHECK(q[0] == Approx(-1.0));
  CHECK(q[1] == Approx(-0.25));
  CHECK(q[2] == Approx(0.5));
  CHECK(q[3] == Approx(0.5));
}
