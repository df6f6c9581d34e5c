// The live simulation driver behind the workbench: frames advance simulated
// time by frame_dt * speed, scrubbing shows recorded frames exactly, replay
// comes from the history, and friction arrows appear while the robot slides.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/io/project_reader.h"
#include "engine/scene/live_scene.h"
#include "engine/scene/palette.h"
#include "engine/task/live_run.h"
#include "engine/task/open_loop_run.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;

namespace {

const ScaleLibrary& library() { return test::shipped_scales(); }

const Project& rearward() {
  static Project p = read_project(test::project_path("three_link_square_rearward.toml").string(), library());
  return p;
}

}  // namespace

TEST_CASE("live run: N frames advance simulated time by N * frame_dt * speed") {
  SimModel model(rearward(), library());
  LiveRun run(model, {1.0 / 30.0, 2.5, 100});
  run.set_playing(true);
  const int n = 40;
  for (int i = 0; i < n; ++i) run.tick();
  const double h = rearward().sim.time_step;
  CHECK(std::abs(run.sim_time() - n * (1.0 / 30.0) * 2.5) <= 0.5 * h + 1e-12);
  CHECK(run.current().t == run.sim_time());
  run.set_playing(false);
  run.tick();
  CHECK(std::abs(run.sim_time() - n * (1.0 / 30.0) * 2.5) <= 0.5 * h + 1e-12);  // paused: no time passes
  run.step_frame();
  CHECK(std::abs(run.sim_time() - (n + 1) * (1.0 / 30.0) * 2.5) <= 0.5 * h + 1e-12);
}

TEST_CASE("live run: the live gait matches run_open_loop at the same time") {
  SimModel model(rearward(), library());
  LiveRun live(model);
  live.simulate_to(1.0);
  Simulator sim(model);
  OpenLoopRun batch = run_open_loop(sim, 1.0, 0.0);
  const LinkPose a = live.current().links[0], b = batch.samples.back().links[0];
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
  CHECK(a.theta == b.theta);
}

TEST_CASE("live run: scrubbing back restores an earlier pose exactly and replay uses the history") {
  SimModel model(rearward(), library());
  LiveRun run(model, {0.05, 1.0, 1000});
  run.set_playing(true);
  for (int i = 0; i < 10; ++i) run.tick();
  const LiveFrame early = run.current();
  for (int i = 0; i < 20; ++i) run.tick();
  const double newest = run.sim_time();
  REQUIRE(run.current().links != early.links);  // the robot moved meanwhile
  run.scrub_to_time(early.t);
  CHECK(run.current().t == early.t);
  CHECK(run.current().links == early.links);
  CHECK(run.com_trace().size() == 11);
  run.tick();  // replays the next recorded frame, no new simulation
  CHECK(run.sim_time() == newest);
  CHECK(std::abs(run.current().t - (early.t + 0.05)) < 1e-9);
  run.scrub(run.frame_count() - 1);
  run.tick();
  CHECK(run.sim_time() > newest);  // at the newest frame, play simulates again
}

TEST_CASE("live run: the history is bounded and reset returns to the initial pose") {
  SimModel model(rearward(), library());
  LiveRun run(model, {0.01, 1.0, 5});
  const LiveFrame first = run.current();
  for (int i = 0; i < 12; ++i) run.step_frame();
  CHECK(run.frame_count() == 5);
  CHECK(run.cursor() == 4);
  run.reset();
  CHECK(run.frame_count() == 1);
  CHECK(run.sim_time() == 0.0);
  CHECK(run.current().links == first.links);
}

TEST_CASE("live run: friction arrows are drawn at every contact while the robot slides") {
  SimModel model(rearward(), library());
  LiveRun run(model);
  run.simulate_to(0.6);
  const LiveFrame& f = run.current();
  REQUIRE(f.forces.size() == model.contacts().size());
  double largest = 0.0;
  for (const ContactForce& c : f.forces) largest = std::max(largest, norm(c.force));
  CHECK(largest > 0.02);  // N; the links weigh 0.98 N
  scene::Scene s = scene::live_run_scene(run);
  int force_arrows = 0;
  for (const scene::Arrow& a : s.arrows)
    if (a.color == scene::palette::force) ++force_arrows;
  CHECK(force_arrows == static_cast<int>(f.forces.size()));
  bool com_trace = false;
  for (const scene::Polyline& l : s.polylines) com_trace = com_trace || l.points.size() == run.com_trace().size();
  CHECK(com_trace);
}
