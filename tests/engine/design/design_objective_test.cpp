#include "engine/design/design_objective.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

RunSummary quarter_turn_east() {
  RunSummary s;
  s.initial_com = {1.0, 1.0};
  s.final_com = {1.3, 1.4};
  s.forward_distance = 0.3;
  s.heading_change = -kPi / 2 - 2 * kPi;  // one and a quarter turns clockwise
  s.heading_dot = std::cos(s.heading_change);
  return s;
}

}  // namespace

TEST_CASE("design objective: each [task] objective scores the run as documented") {
  Project p = test::shipped_project("three_link_spin.toml");
  const RunSummary s = quarter_turn_east();
  p.task.objective = Objective::forward_distance;
  CHECK(objective_score(p, s) == 0.3);
  CHECK(objective_label(p) == "forward_distance_m");
  p.task.objective = Objective::turning;
  CHECK(objective_score(p, s) == Approx(0.0).margin(1e-12));  // -cos(a quarter turn)
  p.task.objective = Objective::rotation;
  CHECK(objective_score(p, s) == Approx(450.0));  // unwrapped, either way round
  CHECK(objective_label(p) == "rotation_deg");
  p.task.objective = Objective::displacement;
  p.task.direction = kPi / 2;
  CHECK(objective_score(p, s) == Approx(0.4));
  p.task.direction = 0.0;
  CHECK(objective_score(p, s) == Approx(0.3));
}

TEST_CASE("design objective: a navigation project cannot be searched with a frozen controller") {
  const Project p = test::shipped_project("three_link_nav.toml");
  CHECK_THAT(
      test::error_of([&] { open_loop_objective(p, test::shipped_scales()); }),
      Catch::Contains(
          "design search with a frozen controller needs \"open_loop\" (got \"point_navigation\")"));
}

TEST_CASE("design objective: a score is the project's run of that design, the same on every call") {
  const Project p = test::shipped_project("three_link_spin.toml");
  const ObjectiveFactory make = open_loop_objective(p, test::shipped_scales());
  auto objective = make();
  const std::vector<double> d = {deg_to_rad(30), deg_to_rad(200), deg_to_rad(90)};
  const std::optional<double> first = objective->score(d);
  REQUIRE(first.has_value());
  objective->score({0.0, 0.0, 0.0});  // anything in between
  CHECK(objective->score(d) == first);
  CHECK(control_steps_per_evaluation(p) == std::lround(p.sim.duration * p.sim.control_rate));
}
