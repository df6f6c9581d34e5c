#include "engine/model/chain_robot.h"

#include <catch2/catch.hpp>

#include "engine/edit/project_validation.h"
#include "engine/task/open_loop_gait.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE(
    "chain robot: N links joined end to end along -x, one servo per joint with its own bus id") {
  ChainSpec spec;
  spec.links = 4;
  spec.length = 0.12;
  const Project p = make_chain_robot(spec);
  REQUIRE(p.links.size() == 4);
  REQUIRE(p.joints.size() == 3);
  for (size_t i = 0; i < p.joints.size(); ++i) {
    const Joint& j = p.joints[i];
    CHECK(j.parent == static_cast<int>(i));
    CHECK(j.child == static_cast<int>(i) + 1);
    CHECK(j.parent_anchor.x == Approx(-0.06));  // the parent's tail...
    CHECK(j.child_anchor.x == Approx(0.06));    // ...meets the child's head
    CHECK(j.servo_id == static_cast<int>(i) + 1);
  }
  CHECK(p.body_length() == Approx(0.48));
  CHECK(p.design.orientation == std::vector<double>(4, 0.0));
}

TEST_CASE("chain robot: the gait is a travelling wave with the given lag per joint") {
  ChainSpec spec;
  spec.amplitude_deg = 30;
  spec.phase_lag_deg = 45;
  const Project p = make_chain_robot(spec);
  REQUIRE(p.task.gait.size() == 4);
  for (size_t i = 0; i < p.task.gait.size(); ++i) {
    CHECK(p.task.gait[i].wave == Wave::sine);
    CHECK(p.task.gait[i].amplitude == Approx(deg_to_rad(30)));
    CHECK(p.task.gait[i].phase == Approx(-deg_to_rad(45) * static_cast<double>(i)));
  }
  spec.wave = "square";
  CHECK(make_chain_robot(spec).task.gait[0].wave == Wave::square);
}

TEST_CASE("chain robot: the built project passes the same validation as a project file") {
  ChainSpec spec;
  spec.links = 7;
  CHECK(edit::validation_error(make_chain_robot(spec), test::shipped_scales()) == "");
}
