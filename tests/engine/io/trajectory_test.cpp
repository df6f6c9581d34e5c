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

TEST_CASE("trajectory: a project's objects are read when the file records them, and left out of older files") {
  // three_link_push: a 6 cm box ('cube') that the robot shoves aside.
  Project p = test::shipped_project("three_link_push.toml");
  REQUIRE(p.world.objects.size() == 1);
  const std::string name = p.world.objects[0].name;
  const std::string links =
      "head_x,head_y,head_theta,mid_x,mid_y,mid_theta,tail_x,tail_y,tail_theta";
  const std::string with = "t," + links + "," + name + "_x," + name + "_y," + name + "_theta\n" +
                           "0,0,0,0,-0.1,0,0,-0.2,0,0,0.5,0,0\n"
                           "2,1,0,0,0.9,0,0,0.8,0,0,0.7,0.2,1\n";
  Trajectory tr = trajectory_from_csv(parse_csv(with, "trajectory.csv"), p);
  REQUIRE(tr.objects.size() == 2);
  const std::vector<LinkPose> o = tr.objects_at(1.0);
  REQUIRE(o.size() == 1);
  CHECK(o[0].x == Approx(0.6));
  CHECK(o[0].y == Approx(0.1));
  CHECK(o[0].theta == Approx(0.5));
  const std::string without = "t," + links + "\n0,0,0,0,-0.1,0,0,-0.2,0,0\n";
  CHECK(trajectory_from_csv(parse_csv(without, "old.csv"), p).objects_at(0.0).empty());
}
