#include "engine/task/observation_layout.h"

#include <catch2/catch.hpp>

#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("observation layout: design, joint angles, joint rates, then the target for navigation") {
  const Project nav = test::shipped_project("robot_y_nav.toml");
  const nlohmann::json layout = observation_layout(nav);
  REQUIRE(layout.size() == 5);
  const int links = static_cast<int>(nav.links.size()),
            joints = static_cast<int>(nav.joints.size());
  const std::vector<std::pair<std::string, int>> expected = {{"cos_orientation", links},
                                                             {"sin_orientation", links},
                                                             {"joint_angle_rad", joints},
                                                             {"joint_rate_rad_s", joints},
                                                             {"target_in_head_frame_m", 2}};
  for (size_t i = 0; i < expected.size(); ++i) {
    CHECK(layout[i]["name"] == expected[i].first);
    CHECK(layout[i]["size"] == expected[i].second);
  }
  CHECK(observation_size(nav) == 2 * links + 2 * joints + 2);
}

TEST_CASE("observation layout: an open-loop project has no target block") {
  const Project p = test::shipped_project("three_link_spin.toml");
  CHECK(observation_layout(p).size() == 4);
  CHECK(observation_size(p) == 2 * 3 + 2 * 2);
}
