#include "engine/edit/project_edit.h"

#include <catch2/catch.hpp>

#include "engine/edit/project_validation.h"
#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;

namespace {

Project three_link() {
  return read_project(test::project_path("three_link_square_rearward.toml").string(), test::shipped_scales());
}

}  // namespace

TEST_CASE("project_edit: removing a link removes its joints and gait entries and renumbers") {
  Project p = three_link();
  p.design.orientation = {0.1, 0.2, 0.3};
  edit::remove_link(p, 1);  // mid: both joints touch it
  CHECK(p.links.size() == 2);
  CHECK(p.joints.empty());
  CHECK(p.task.gait.empty());
  CHECK(p.design.orientation == std::vector<double>{0.1, 0.3});
  CHECK(p.design.frozen.size() == 2);

  Project q = three_link();
  edit::remove_link(q, 0);  // head: only joint 'neck' goes, 'waist' is renumbered
  REQUIRE(q.joints.size() == 1);
  CHECK(q.joints[0].name == "waist");
  CHECK(q.joints[0].parent == 0);
  CHECK(q.joints[0].child == 1);
  REQUIRE(q.task.gait.size() == 1);
  CHECK(q.task.gait[0].joint == 0);
  CHECK(edit::validation_error(q, test::shipped_scales()).empty());
}

TEST_CASE("project_edit: a link added to the tail with a joint gives a valid, longer robot") {
  Project p = three_link();
  int i = edit::add_link(p, "iso_0.8", 2);
  CHECK(i == 3);
  CHECK(p.links[3].name == "link1");
  CHECK(p.links[3].scale == "iso_0.8");
  CHECK(p.design.orientation.size() == 4);
  REQUIRE(p.joints.size() == 3);
  CHECK(p.joints[2].parent == 2);
  CHECK(p.joints[2].child == 3);
  CHECK(p.joints[2].servo_id == 3);  // 1 and 2 are taken
  CHECK(edit::validation_error(p, test::shipped_scales()).empty());
}

TEST_CASE("project_edit: an unattached link is reported by the same validation as squama check") {
  Project p = three_link();
  edit::add_link(p, "rearward");
  std::string error = edit::validation_error(p, test::shipped_scales());
  CHECK(error.find("link[4] (link1)") != std::string::npos);
  CHECK(error.find("is connected to nothing") != std::string::npos);
  edit::remove_joint(p, 0);
  edit::remove_link(p, 3);
  CHECK(edit::validation_error(p, test::shipped_scales()).find("connected to nothing") != std::string::npos);
}

TEST_CASE("project_edit: rename, orientation and scale edits") {
  Project p = three_link();
  BodyInitial b;
  b.link = "mid";
  b.link_index = 1;
  p.initial.bodies.push_back(b);
  edit::rename_link(p, 1, "torso");
  CHECK(p.links[1].name == "torso");
  CHECK(p.initial.bodies[0].link == "torso");
  CHECK(edit::validation_error(p, test::shipped_scales()).empty());
  edit::rename_link(p, 1, "head");
  CHECK(edit::validation_error(p, test::shipped_scales()).find("duplicate link name 'head'") != std::string::npos);

  edit::set_orientation(p, 2, -kPi / 2);
  CHECK(p.design.orientation[2] == Approx(1.5 * kPi));
  edit::set_scale(p, 0, "directional", test::shipped_scales());
  CHECK(p.links[0].scale == "directional");
  CHECK_THROWS_AS(edit::set_scale(p, 0, "rearwards", test::shipped_scales()), UserError);
}
