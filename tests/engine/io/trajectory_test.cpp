// io/trajectory: trajectory.csv read back as link poses over time.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/io/trajectory.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("trajectory: poses are read per link and interpolated in time") {
  Project p = test::shipped_project("three_link_square_rearward.toml");
  std::string csv =
      "t,com_x,head_x,head_y,head_theta,mid_x,mid_y,mid_theta,tail_x,tail_y,tail_theta\n"
      "0,0,0,0,3.1,-0.1,0,0,-0.2,0,0\n"
      "1,0,1,2,-3.1,0.9,2,0,0.8,2,0\n";
  Trajectory tr = trajectory_from_csv(parse_csv(csv, "trajectory.csv"), p);
  auto q = tr.at(0.5);
  CHECK(q[0].x == Approx(0.5));
  CHECK(q[0].y == Approx(1.0));
  CHECK(std::abs(wrap_pi(q[0].theta - kPi)) < 1e-9);  // the short way round through pi
  CHECK(tr.at(5.0)[2].x == Approx(0.8));
  CHECK_THROWS(trajectory_from_csv(parse_csv("t,head_x\n0,1\n", "short.csv"), p));
}
