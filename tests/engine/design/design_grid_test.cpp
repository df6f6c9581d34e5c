#include "engine/design/design_grid.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

Project spin(double seconds = 1.0) {
  Project p = test::shipped_project("three_link_spin.toml");
  p.sim.duration = seconds;
  return p;
}

}  // namespace

TEST_CASE(
    "design grid: every combination of the free links, the last varying fastest, frozen links "
    "kept") {
  Project p = spin();
  std::vector<std::vector<double>> d = grid_designs(p, deg_to_rad(90));
  REQUIRE(d.size() == 64);
  CHECK(d[1] == std::vector<double>{0.0, 0.0, deg_to_rad(90)});
  CHECK(d[4] == std::vector<double>{0.0, deg_to_rad(90), 0.0});
  CHECK(d[63] == std::vector<double>{deg_to_rad(270), deg_to_rad(270), deg_to_rad(270)});
  p.design.frozen = {false, true, false};
  p.design.orientation[1] = 0.5;
  d = grid_designs(p, deg_to_rad(90));
  REQUIRE(d.size() == 16);
  for (const auto& x : d) CHECK(x[1] == 0.5);
  CHECK_THAT(test::error_of([&] { grid_designs(p, deg_to_rad(7)); }),
             Catch::Contains("must divide 360 deg"));
  CHECK_THAT(test::error_of([&] { grid_designs(spin(), deg_to_rad(1)); }),
             Catch::Contains("at most 10^6"));
}

TEST_CASE(
    "design grid: each score is the objective of that design, for any worker count, and resumes") {
  const Project p = spin();
  const ObjectiveFactory make = open_loop_objective(p, test::shipped_scales());
  GridOptions o;
  o.step = deg_to_rad(120);  // 27 designs
  const std::filesystem::path first = test::temp_dir("design_grid_one");
  o.out_dir = first.string();
  const GridResult one = run_grid(p, make, o);
  REQUIRE(one.finished);
  REQUIRE(one.scores.size() == 27);
  auto objective = make();
  for (size_t k : {0u, 13u, 26u}) CHECK(objective->score(one.designs[k]) == one.scores[k]);
  for (size_t k = 0; k < one.scores.size(); ++k)
    CHECK(one.scores[k] <= one.scores[static_cast<size_t>(one.best)]);

  o.workers = 2;
  o.out_dir = test::temp_dir("design_grid_two").string();
  o.stop_after = 10;  // killed after 10 designs...
  const GridResult part = run_grid(p, make, o);
  CHECK_FALSE(part.finished);
  CHECK(part.scores.size() == 10);
  o.stop_after = 0;
  o.resume = true;  // ...and resumed
  const GridResult two = run_grid(p, make, o);
  REQUIRE(two.finished);
  CHECK(two.scores == one.scores);
  CHECK(read_file(std::filesystem::path(o.out_dir) / "grid.csv") == read_file(first / "grid.csv"));
  // Resuming another grid into that folder is refused, naming the file and row.
  o.step = deg_to_rad(90);
  CHECK_THAT(test::error_of([&] { run_grid(p, make, o); }),
             Catch::Contains("grid.csv:3: row 1 is not design 1"));
}
