// sim/initial_state: every run starts from the same state for a given design:
// a reset forgets the earlier run, and the design can change between runs.
#include <catch2/catch.hpp>

#include "engine/parsing/project_reader.h"
#include "engine/task/open_loop_run.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("simulator: orientations can change between runs of one simulator") {
  Project p = test::shipped_project("three_link_square_rearward.toml");
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  RunSummary first = run_open_loop(sim, 1.0, 0.0).summary;
  sim.reset({3.14159, 3.14159, 3.14159});  // scales now point forward
  RunSummary flipped = run_open_loop(sim, 1.0, 0.0).summary;
  CHECK(first.forward_distance > 0.05);
  CHECK(flipped.forward_distance < 0.0);
  sim.reset({0.0, 0.0, 0.0});
  CHECK(run_open_loop(sim, 1.0, 0.0).summary.final_com.x == first.final_com.x);
}

TEST_CASE("simulator: simulators sharing one model, used in turn on one thread, do not disturb each other") {
  Project p = read_project(test::project_path("three_link_square_rearward.toml").string(), test::shipped_scales());
  SimModel model(p, test::shipped_scales());
  Simulator a(model), b(model);
  b.reset({1.0, 2.0, 3.0});
  RunSummary rb = run_open_loop(b, 1.0, 0.0).summary;
  RunSummary ra = run_open_loop(a, 1.0, 0.0).summary;
  Simulator c(model);
  RunSummary rc = run_open_loop(c, 1.0, 0.0).summary;
  CHECK(ra.final_com.x == rc.final_com.x);  // bit-identical
  CHECK(ra.final_com.y == rc.final_com.y);
  CHECK(rb.final_com.x != ra.final_com.x);
  a.reset();
  RunSummary again = run_open_loop(a, 1.0, 0.0).summary;
  CHECK(again.final_com.x == ra.final_com.x);
}
