#include "engine/scene/live_scene.h"

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "engine/problem/live_run.h"
#include "engine/sim/sim_model.h"
#include "scale_library_fixture.h"

using namespace squama;
using namespace squama::scene;

TEST_CASE("live scene: a contact's full weight at mu = 1 draws as 40% of the mean link length") {
  const Project p = test::shipped_project("three_link_square_rearward.toml");
  double length = 0, mass = 0;
  for (const Link& l : p.links) length += l.length, mass += l.mass;
  const double n = static_cast<double>(p.links.size());
  CHECK(force_arrow_scale(p) * (mass / n * 9.81 / 2) == Approx(0.4 * length / n));
  CHECK(force_arrow_scale(Project{}) == 0.05);
}

TEST_CASE(
    "live scene: the frame shows every link, a friction arrow per sliding contact and the time") {
  const Project p = test::shipped_project("three_link_square_rearward.toml");
  const SimModel model(p, test::shipped_scales());
  LiveRun run(model);
  const Scene s = live_scene_at(run, 0.3);
  CHECK(run.sim_time() == Approx(0.3).margin(1e-9));
  CHECK(s.boxes.size() >= p.links.size());
  // One friction arrow per contact force in the frame (the gait makes links slide).
  LiveFrame no_forces = run.current();
  REQUIRE(no_forces.forces.size() == model.contacts().size());
  no_forces.forces.clear();
  const Scene bare = live_frame_scene(p, no_forces, run.com_trace());
  CHECK(s.arrows.size() - bare.arrows.size() == model.contacts().size());
  CHECK_THAT(s.title, Catch::Contains("t = 0.30 s"));
  // The COM trace was recorded at least every 0.01 s on the way there.
  CHECK(run.frame_count() >= 30);
}

TEST_CASE("live scene: point navigation shows the target and the arrivals in the title") {
  const Project p = test::shipped_project("three_link_nav.toml");
  const SimModel model(p, test::shipped_scales());
  LiveRun run(model);
  const Scene s = live_scene_at(run, 0.5);
  CHECK_THAT(s.title, Catch::Contains("targets reached: 0"));
  CHECK(s.circles.size() >= 1);  // the target with its arrival radius
}

TEST_CASE("live scene: the title says when the live run is past the episode eval would stop at") {
  const Project p = test::shipped_project("robot_s_push_capsule.toml");
  const SimModel model(p, test::shipped_scales());
  LiveRun run(model);
  LiveFrame f = run.current();
  const double episode = p.task.episode_seconds;
  f.t = episode;
  CHECK_THAT(live_frame_scene(p, f, {}).title, !Catch::Contains("episode"));
  f.t = episode + 1.0;
  CHECK_THAT(live_frame_scene(p, f, {}).title,
             Catch::Contains(fmt::format("past the {:g} s episode", episode)));
  f.delivered_at = episode - 2.0;  // delivered in time: counted by eval
  CHECK_THAT(live_frame_scene(p, f, {}).title, !Catch::Contains("after the"));
  f.delivered_at = episode + 0.5;  // delivered late: eval would not count it
  const std::string late = live_frame_scene(p, f, {}).title;
  CHECK_THAT(late, Catch::Contains(fmt::format("delivered at {:.1f} s (after the {:g} s episode)",
                                               episode + 0.5, episode)));
  CHECK_THAT(late, !Catch::Contains("past the"));
}
