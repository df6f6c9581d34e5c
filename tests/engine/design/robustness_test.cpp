#include "engine/design/robustness.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

Project spin(double seconds = 2.0) {
  Project p = test::shipped_project("three_link_spin.toml");
  p.sim.duration = seconds;
  return p;
}

const std::vector<double> kDesign = {deg_to_rad(170), deg_to_rad(287), deg_to_rad(272)};

}  // namespace

TEST_CASE("robustness: with no perturbation every trial is the nominal design, bit for bit") {
  const Project p = spin();
  RobustnessOptions o;
  o.trials = 3;
  const RobustnessResult r = evaluate_robustness(p, test::shipped_scales(), kDesign, o);
  REQUIRE(r.trials.size() == 3);
  CHECK(r.nominal.rotation_deg > 10.0);
  for (const RobustnessTrial& t : r.trials) {
    CHECK(t.orientation == kDesign);
    CHECK(t.rotation_deg == r.nominal.rotation_deg);
    CHECK(t.score == r.nominal.score);
  }
  CHECK(r.std_rotation_deg == 0.0);
  CHECK(r.mean_rotation_deg == r.nominal.rotation_deg);
}

TEST_CASE(
    "robustness: perturbed links stay within +-perturb, and the result does not depend on the "
    "workers") {
  const Project p = spin();
  RobustnessOptions o;
  o.perturb = deg_to_rad(10);
  o.trials = 6;
  o.seed = 4;
  const RobustnessResult one = evaluate_robustness(p, test::shipped_scales(), kDesign, o);
  o.workers = 2;
  const RobustnessResult two = evaluate_robustness(p, test::shipped_scales(), kDesign, o);
  bool moved = false;
  for (size_t k = 0; k < one.trials.size(); ++k) {
    for (size_t i = 0; i < kDesign.size(); ++i) {
      const double off = std::abs(wrap_pi(one.trials[k].orientation[i] - kDesign[i]));
      CHECK(off <= deg_to_rad(10) + 1e-12);
      moved = moved || off > deg_to_rad(1);
    }
    CHECK(two.trials[k].orientation == one.trials[k].orientation);
    CHECK(two.trials[k].rotation_deg == one.trials[k].rotation_deg);
  }
  CHECK(moved);
  CHECK(one.min_rotation_deg <= one.mean_rotation_deg);
  CHECK(one.mean_rotation_deg <= one.max_rotation_deg);
  const nlohmann::json j = robustness_json(p, one, o);
  CHECK(j["trials"] == 6);
  CHECK(j["perturb_deg"].get<double>() == Approx(10.0));
  CHECK(j["nominal_rotation_deg"] == one.nominal.rotation_deg);
  CHECK(j.contains("nominal_rotation_deg"));
  CHECK(j["objective"] == "rotation_deg");
  const std::string csv = robustness_trials_csv(p, one);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 1 + 6);  // header, nominal, trials
}

TEST_CASE("robustness: a navigation project is a user error naming the file") {
  const Project p = test::shipped_project("three_link_nav.toml");
  CHECK_THAT(test::error_of(
                 [&] { evaluate_robustness(p, test::shipped_scales(), p.design.orientation, {}); }),
             Catch::Contains(
                 "three_link_nav.toml: [task] type: robustness runs the frozen open-loop gait"));
}
