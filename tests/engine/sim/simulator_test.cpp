// sim/simulator: the owner of one worker's state; workers with a model each
// reproduce the serial run bit for bit on threads.
#include <catch2/catch.hpp>

#include <thread>

#include "engine/task/open_loop_run.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("simulator: two threads with a model each reproduce the serial run bit for bit") {
  // Simbody 3.7 cannot realize one System from two threads at once (its force
  // subsystem keeps one task object for realize(Dynamics)): a worker owns its
  // SimModel; the Project and scale library are what is shared, read-only.
  Project p = test::shipped_project("three_link_square_rearward.toml");
  SimModel serial_model(p, test::shipped_scales());
  Simulator serial_sim(serial_model);
  RunSummary serial = run_open_loop(serial_sim, 1.0, 0.0).summary;
  RunSummary results[2];
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      SimModel model(p, test::shipped_scales());
      Simulator sim(model);
      results[t] = run_open_loop(sim, 1.0, 0.0).summary;
    });
  for (auto& th : threads) th.join();
  for (const RunSummary& r : results) {
    CHECK(r.final_com.x == serial.final_com.x);
    CHECK(r.final_com.y == serial.final_com.y);
  }
}
