#include "engine/design/codesign_problem.h"

#include <catch2/catch.hpp>

#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE(
    "codesign problem: a proposer sees every link with its friction profile, start design and "
    "freeze") {
  Project p = test::shipped_project("three_link_nav.toml");
  p.design.orientation[1] = deg_to_rad(45);
  p.design.frozen = {false, true, false};
  const nlohmann::json j = codesign_problem_json(p, test::shipped_scales());
  const nlohmann::json& links = j["robot"]["links"];
  REQUIRE(links.size() == p.links.size());
  for (size_t i = 0; i < p.links.size(); ++i) {
    CHECK(links[i]["name"] == p.links[i].name);
    CHECK(links[i]["scale"] == p.links[i].scale);
    const ScaleType& s = test::shipped_scales().at(p.links[i].scale);
    REQUIRE(links[i]["mu"].size() == 8);
    for (size_t k = 0; k < 8; ++k) CHECK(links[i]["mu"][k] == s.mu[k]);
  }
  CHECK(links[1]["start_orientation_deg"].get<double>() == Approx(45.0));
  CHECK(links[1]["frozen"] == true);
  CHECK(links[0]["frozen"] == false);
}

TEST_CASE(
    "codesign problem: joints by link name with limits in degrees, the task and the objective "
    "stated") {
  const Project p = test::shipped_project("three_link_nav.toml");
  const nlohmann::json j = codesign_problem_json(p, test::shipped_scales());
  REQUIRE(j["robot"]["joints"].size() == p.joints.size());
  const nlohmann::json& j0 = j["robot"]["joints"][0];
  CHECK(j0["parent"] == p.links[static_cast<size_t>(p.joints[0].parent)].name);
  CHECK(j0["limits_deg"][1].get<double>() == Approx(rad_to_deg(p.joints[0].upper)));
  CHECK(j["task"]["type"] == "point_navigation");
  CHECK(j["task"]["episode_seconds"] == p.task.episode_seconds);
  CHECK(j["friction"].get<std::string>().find("45*k degrees") != std::string::npos);
  CHECK(j["objective"].is_string());
}
