#include "engine/edit/project_validation.h"

#include <catch2/catch.hpp>

#include <limits>

#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE(
    "project validation: an unedited project is valid, an edit is checked by the reader's rules") {
  Project p = test::shipped_project("three_link_nav.toml");
  CHECK(edit::validation_error(p, test::shipped_scales()) == "");
  p.links[1].mass = -1.0;
  CHECK_THAT(edit::validation_error(p, test::shipped_scales()), Catch::Contains("mass"));
  p = test::shipped_project("three_link_nav.toml");
  p.links[0].scale = "velcro";
  CHECK_THAT(edit::validation_error(p, test::shipped_scales()), Catch::Contains("velcro"));
  p = test::shipped_project("three_link_nav.toml");
  p.sim.time_step = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(edit::validation_error(p, test::shipped_scales()), Catch::Contains("time_step"));
}

TEST_CASE("project validation: a joint to a link that does not exist is reported, not a crash") {
  Project p = test::shipped_project("three_link_nav.toml");
  p.joints[0].child = 0;  // a link jointed to itself
  CHECK(edit::validation_error(p, test::shipped_scales()) != "");
}
