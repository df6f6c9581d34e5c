// The live simulation driver behind the workbench: frames advance simulated
// time by frame_dt * speed, scrubbing shows recorded frames exactly, replay
// comes from the history, and friction arrows appear while the robot slides.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/parsing/project_reader.h"
#include "engine/scene/live_scene.h"
#include "engine/scene/palette.h"
#include "engine/problem/live_run.h"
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

namespace {

const Project& navigation() {
  static const Project p = test::shipped_project("three_link_nav.toml");
  return p;
}

// A fixed action rule that depends on the observation, so any difference in
// what the live run observes changes the motion.
void steer(const double* obs, double* action, int observations, int actions) {
  for (int j = 0; j < actions; ++j) action[j] = std::tanh(3.0 * obs[observations - 2 + (j % 2)] + 0.5 * j);
}

}  // namespace

namespace {

// `steps` control steps of `env` under `rule`, as training steps it; the link poses after.
template <class Env>
std::vector<LinkPose> run_direct(Env& env, const ActionRule& rule, int steps, Rng& rng) {
  std::vector<double> obs(env.observation_size()), action(env.action_size());
  for (int k = 0; k < steps; ++k) {
    env.observe(obs.data());
    rule(obs.data(), action.data());
    env.step(action.data(), rng);
  }
  std::vector<LinkPose> poses;
  env.simulator().link_poses(poses);
  return poses;
}

}  // namespace

TEST_CASE("live run: point navigation plays the task exactly as the environment steps it") {
  SimModel model(navigation(), library());
  PointNavigation env(model, navigation().design.orientation);
  const int no = env.observation_size(), na = env.action_size();
  ActionRule rule = [no, na](const double* obs, double* action) { steer(obs, action, no, na); };
  LiveRunOptions options;
  options.seed = 7;
  LiveRun live(model, options, rule);
  REQUIRE(std::string(live.controller()) == "policy");
  const int control_steps = 8;
  live.simulate_to(control_steps * env.control_period());

  SimModel model2(navigation(), library());
  PointNavigation direct(model2, navigation().design.orientation);
  Rng rng(7, 0);
  direct.reset(rng);
  REQUIRE(live.frame(0).targets.size() == 1);
  CHECK(live.frame(0).targets[0].x == direct.target().x);
  CHECK(live.frame(0).targets[0].y == direct.target().y);
  const std::vector<LinkPose> poses = run_direct(direct, rule, control_steps, rng);
  CHECK(live.current().links[0] == poses[0]);
  CHECK(live.current().links[2] == poses[2]);
  CHECK(live.current().targets[0].x == direct.target().x);
  CHECK(live.current().targets_reached == direct.nav_metrics().targets_reached);
}

TEST_CASE("live run: a navigation target is replaced on every arrival and counted") {
  // Targets placed inside the arrival radius: every control step arrives.
  Project p = navigation();
  p.task.target_distance = 0.5 * p.task.arrival_radius;
  SimModel model(p, library());
  LiveRun live(model);
  CHECK(std::string(live.controller()) == "zero actions (no policy)");
  const Vec2 first = live.current().targets.at(0);
  live.simulate_to(4 * model.steps_per_control() * p.sim.time_step);
  CHECK(live.current().targets_reached == 4);
  CHECK(norm(live.current().targets.at(0) - first) > 1e-6);
  const scene::Scene s = scene::live_run_scene(live);
  bool titled = false, ringed = false;
  for (const scene::Label& l : s.labels) titled = titled || l.text.find("targets reached: 4") != std::string::npos;
  for (const scene::Circle& c : s.circles)
    ringed = ringed || (c.outline == scene::palette::target && c.radius == p.task.arrival_radius &&
                        c.center.x == live.current().targets[0].x);
  CHECK(titled);
  CHECK(ringed);
}

TEST_CASE("live run: open-loop gaits are labelled and draw no target") {
  SimModel model(rearward(), library());
  LiveRun live(model);
  CHECK(std::string(live.controller()) == "open-loop gait");
  live.simulate_to(0.5);
  CHECK(live.current().targets.empty());
  REQUIRE(live.current().bodies.size() == rearward().links.size());
  // Planar bodies rest on the ground in the 3D view: centres at half height.
  CHECK(live.current().bodies[0].p[2] == Approx(0.5 * rearward().links[0].height));
  CHECK(live.current().bodies[0].p[0] == live.current().links[0].x);
}

namespace {

// A fixed delivery controller: every joint driven by the object's bearing
// (its y in the head frame) through `drive(bearing, joint)`.
template <class Drive>
ActionRule bearing_rule(const SimModel& model, int actions, Drive drive) {
  return
      [=, links = model.link_count(), joints = model.joint_count()](const double* obs, double* a) {
        const double bearing = obs[2 * links + 2 * joints + 1];
        for (int j = 0; j < actions; ++j) a[j] = drive(bearing, j);
      };
}

}  // namespace

TEST_CASE("live run: delivery plays the task exactly as the environment steps it, the object where the task put it") {
  const Project p = test::shipped_project("robot_s_push_cube.toml");
  SimModel model(p, library());
  Delivery env(model, p.design.orientation);
  // A fixed wiggle: every joint driven by the sign of the object's bearing.
  ActionRule rule = bearing_rule(model, env.action_size(), [](double b, int j) {
    return (j % 2 ? -1.0 : 1.0) * (b > 0 ? 0.8 : -0.8);
  });
  LiveRunOptions options;
  options.seed = 5;
  LiveRun live(model, options, rule);
  REQUIRE(std::string(live.controller()) == "policy");
  const int control_steps = 6;
  live.simulate_to(control_steps * env.control_period());

  SimModel model2(p, library());
  Delivery direct(model2, p.design.orientation);
  Rng rng(5, 0);
  direct.reset(rng);
  REQUIRE(live.frame(0).objects.size() == 1);
  CHECK(live.frame(0).objects[0].origin() == direct.object_position());  // the same seeded place
  const std::vector<LinkPose> poses = run_direct(direct, rule, control_steps, rng);
  CHECK(live.current().links[0] == poses[0]);
  CHECK(live.current().objects[0].origin() == direct.object_position());
  CHECK(live.current().targets.empty());  // the zone is drawn from the project, not as a target
}

TEST_CASE("live run: episode K at seed S starts and plays as episode K of evaluate() at seed S") {
  const Project p = test::shipped_project("robot_s_push_capsule.toml");
  SimModel model(p, library());
  Delivery env(model, p.design.orientation);
  ActionRule rule = bearing_rule(model, env.action_size(),
                                 [](double b, int j) { return std::tanh(2.0 * b + 0.3 * j); });
  const int episode = 2, steps = 5;
  Vec2 start, object_after;
  LinkPose head_after;
  evaluate(env, rule, episode + 1, 9, [&](int k, int step, const Environment&) {
    if (k != episode) return;
    if (step == -1) start = env.object_position();
    if (step == steps - 1) {
      object_after = env.object_position();
      std::vector<LinkPose> poses;
      env.simulator().link_poses(poses);
      head_after = poses[0];
    }
  });
  LiveRunOptions options;
  options.seed = 9;
  options.episode = episode;
  LiveRun live(model, options, rule);
  CHECK(live.frame(0).objects[0].origin() == start);
  live.simulate_to(steps * env.control_period());
  CHECK(live.current().links[0] == head_after);
  CHECK(live.current().objects[0].origin() == object_after);
  // Another episode starts elsewhere.
  options.episode = 0;
  LiveRun other(model, options, rule);
  CHECK_FALSE(other.frame(0).objects[0].origin() == start);
}

TEST_CASE("live run: a delivery records when the object reached the zone, and the object's path") {
  Project p = test::shipped_project("robot_s_push_capsule.toml");
  SimModel undelivered(p, library());
  LiveRun far(undelivered, {}, nullptr);
  far.simulate_to(2.0);
  CHECK(far.current().delivered_at < 0);
  CHECK_THAT(scene::live_run_scene(far).title, Catch::Contains("not delivered"));
  p.task.delivery.zone_radius = 5.0;  // the object starts inside: delivered after the first control step
  SimModel model(p, library());
  LiveRun live(model, {}, nullptr);
  CHECK(live.current().delivered_at < 0);
  live.simulate_to(2.0);
  CHECK(live.current().delivered_at == Approx(Delivery(model, p.design.orientation).control_period()));
  CHECK_THAT(scene::live_run_scene(live).title, Catch::Contains("delivered at 0.5 s"));
  const std::vector<std::vector<Vec2>> traces = live.object_traces();
  REQUIRE(traces.size() == 1);
  CHECK(traces[0].size() == live.frame_count());
  CHECK(traces[0].front() == live.frame(0).objects[0].origin());
  live.reset();
  CHECK(live.current().delivered_at < 0);
}

TEST_CASE("live run: a ski project plays its task, with the stop target placed from the body's start") {
  const Project p = test::shipped_project("ski.toml");
  SimModel model(p, test::shipped_scales());
  LiveRun run(model);
  REQUIRE(run.current().targets.size() == 1);
  const Vec2 target = rest_poses(p)[0].to_world(p.task.ski.target);
  // The body starts tilted onto the slope (its centre shifted uphill along the
  // normal), so its start frame is within a body height of the rest pose's.
  CHECK(norm(run.current().targets[0] - target) < 0.1);
  for (int k = 0; k < 20; ++k) run.step_frame();
  CHECK(run.current().t > 0.0);
  CHECK(run.current().bodies[1].p[2] < run.current().bodies[0].p[2] - 0.1);  // boards under the body
}
