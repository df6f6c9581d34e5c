#include "engine/task/open_loop_run.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "engine/io/csv_table.h"
#include "engine/io/trajectory.h"
#include "engine/sim/sim_model.h"
#include "engine/sim/simulator.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE(
    "open loop run: the body heading is the mass-weighted circular mean, across the +-pi seam") {
  Project p = test::shipped_project("three_link_square_rearward.toml");
  std::vector<LinkPose> links(3);
  links[0].theta = deg_to_rad(179);
  links[1].theta = deg_to_rad(-179);
  links[2].theta = kPi;
  CHECK(std::abs(wrap_pi(body_heading(p, links) - kPi)) < 1e-12);
  links = {{0, 0, 0.0}, {0, 0, 0.0}, {0, 0, kPi / 2}};
  p.links[2].mass = 2.0 * (p.links[0].mass + p.links[1].mass);  // two thirds of the mass at 90 deg
  CHECK(body_heading(p, links) == Approx(std::atan2(2.0, 1.0)));
}

TEST_CASE(
    "open loop run: 2 s of the square wave, sampled every 0.5 s, summarized from its own samples") {
  const Project p = test::shipped_project("three_link_square_rearward.toml");
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  const OpenLoopRun run = run_open_loop(sim, 2.0, 0.5);
  REQUIRE(run.samples.size() == 5);
  for (size_t k = 0; k < run.samples.size(); ++k)
    CHECK(run.samples[k].t == Approx(0.5 * static_cast<double>(k)));
  const RunSummary& s = run.summary;
  CHECK(s.sim_steps == 2000);
  CHECK(s.sim_seconds == Approx(2.0));
  CHECK(s.initial_com.x == run.samples.front().com.x);
  CHECK(s.final_com.y == run.samples.back().com.y);
  CHECK(s.com_displacement == Approx(norm(s.final_com - s.initial_com)));
  CHECK(s.com_path_length >= s.com_displacement);
  CHECK(s.com_displacement > 0.005);  // the gait moves the robot
  CHECK(s.heading_dot == Approx(std::cos(s.heading_change)));
  // It resets first: a second run from the same simulator is the same run.
  const OpenLoopRun again = run_open_loop(sim, 2.0, 0.5);
  CHECK(again.summary.final_com.x == s.final_com.x);
  CHECK(again.summary.heading_change == s.heading_change);
}

TEST_CASE("open loop run: trajectory.csv has the documented columns and one row per sample") {
  const Project p = test::shipped_project("three_link_square_rearward.toml");
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  const OpenLoopRun run = run_open_loop(sim, 1.0, 0.25);
  const CsvTable t = parse_csv(trajectory_csv(p, run.samples), "trajectory.csv");
  CHECK(t.columns.size() == 4 + p.joints.size() + 3 * p.links.size());
  CHECK(t.columns[3] == "heading_rad");
  CHECK(t.column(p.joints[0].name + "_rad") == 4);
  CHECK(t.column(p.links[2].name + "_theta") >= 0);
  CHECK(t.rows.size() == run.samples.size());
  const nlohmann::json j = summary_json(run.summary);
  CHECK(j["heading_change_deg"].get<double>() == Approx(rad_to_deg(run.summary.heading_change)));
}

TEST_CASE("open loop run: trajectory.csv records every object's pose, so a replay draws the box where it was shoved") {
  const Project p = test::shipped_project("three_link_push.toml");
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  const OpenLoopRun run = run_open_loop(sim, p.sim.duration, 0.5);
  const CsvTable t = parse_csv(trajectory_csv(p, run.samples), "trajectory.csv");
  const std::string o = p.world.objects[0].name;
  CHECK(t.columns.size() == 4 + p.joints.size() + 3 * p.links.size() + 3);
  REQUIRE(t.column(o + "_x") >= 0);
  const Trajectory tr = trajectory_from_csv(t, p);
  const LinkPose first = tr.objects_at(tr.start())[0], last = tr.objects_at(tr.end())[0];
  CHECK(norm(last.origin() - first.origin()) > 0.05);  // the robot moved it
  CHECK(first.x == Approx(run.samples.front().objects[0].x).margin(1e-6));
}
