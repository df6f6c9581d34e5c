#include <catch2/catch.hpp>

#include <cmath>

#include "engine/parsing/project_reader.h"
#include "engine/io/trajectory.h"
#include "engine/model/rest_pose.h"
#include "engine/scene/curves_scene.h"
#include "engine/scene/friction_chart.h"
#include "engine/scene/palette.h"
#include "engine/scene/robot_scene.h"
#include "engine/scene/ticks.h"
#include "engine/scene/topology_scene.h"
#include "engine/scene/view.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::scene;

namespace {

Project three_link() {
  return read_project(test::project_path("three_link_square_rearward.toml").string(), test::shipped_scales());
}

const Polyline* find_line(const Scene& s, Color c) {
  for (const auto& l : s.polylines)
    if (l.color == c && l.closed) return &l;
  return nullptr;
}

}  // namespace

TEST_CASE("robot_scene: one box per link at its pose, with the link's size") {
  Project p = three_link();
  Scene s = scene_from_poses(p, rest_poses(p));
  REQUIRE(s.boxes.size() == 3);
  CHECK(s.boxes[1].center.x == Approx(-0.1));
  CHECK(s.boxes[1].half_extent.x == Approx(0.05));
  CHECK(s.circles.size() == 2);  // joints
  Extent e = s.extent;
  CHECK(e.min.x < -0.25);
  CHECK(e.max.x > 0.05);
}

TEST_CASE("friction_chart: raw profile points sit at mu_k along k*45deg + orientation") {
  const ScaleType& rear = test::shipped_scales().at("rearward");
  double d = deg_to_rad(30);
  Scene s = friction_chart_scene(rear, d);
  const Polyline* raw = find_line(s, palette::raw_profile);
  const Polyline* eff = find_line(s, palette::effective_profile);
  REQUIRE(raw);
  REQUIRE(eff);
  REQUIRE(raw->points.size() == 8);
  for (int k = 0; k < 8; ++k) {
    double angle = std::atan2(raw->points[k].y, raw->points[k].x);
    CHECK(std::abs(wrap_pi(angle - (k * kPi / 4 + d))) < 1e-12);
    CHECK(norm(raw->points[k]) == Approx(rear.mu[k]));
    CHECK(norm(eff->points[k]) <= norm(raw->points[k]) + 1e-12);  // effective never exceeds raw
  }
}

TEST_CASE("friction_chart: one chart per link, side by side") {
  Project p = three_link();
  Scene all = friction_charts_scene(p, test::shipped_scales());
  Scene one = friction_charts_scene(p, test::shipped_scales(), 1);
  CHECK(all.boxes.empty());
  CHECK(all.extent.max.x - all.extent.min.x ==
        Approx(3 * (one.extent.max.x - one.extent.min.x)));
}

TEST_CASE("topology_scene: a chain is laid out along +x from its root, one node per link") {
  Project p = three_link();
  auto at = topology_layout(p);
  CHECK(at[0].x < at[1].x);
  CHECK(at[1].x < at[2].x);
  CHECK(at[0].y == at[2].y);
  Scene s = topology_scene(p);
  CHECK(s.circles.size() == 3);
  CHECK(s.polylines.size() == 2);
}

TEST_CASE("view: fit_view shows the whole extent centred with the margin") {
  Extent e{{-1, -0.5}, {1, 0.5}};
  View v = fit_view(e, 420, 100, 10);
  CHECK(v.to_pixel({-1, 0}).x == Approx(130));
  CHECK(v.to_pixel({1, 0}).x == Approx(290));
  CHECK(v.to_pixel({0, 0.5}).y == Approx(10));
  CHECK(v.to_pixel({0, -0.5}).y == Approx(90));
  Vec2 w = v.to_world({123, 45});
  v.zoom_at({123, 45}, 2.5);
  CHECK(norm(v.to_world({123, 45}) - w) < 1e-12);
}

TEST_CASE("ticks: round steps that cover the range") {
  CHECK(nice_step(0.3) == Approx(0.5));
  CHECK(nice_step(7) == Approx(10));
  auto t = nice_ticks(0.13, 9.7, 5);
  CHECK(t.front() <= 0.13);
  CHECK(t.back() >= 9.7);
  CHECK(tick_label(0.25, 0.05) == "0.25");
}

TEST_CASE("curves_scene: one polyline per column, inside the plot box, with a legend") {
  CsvTable t = parse_csv("step,reward,note,loss\n0,1,a,5\n1,2,b,4\n2,4,c,3\n", "log.csv");
  CHECK(t.numeric == std::vector<bool>{true, true, false, true});
  auto ys = numeric_columns_except(t, 0);
  REQUIRE(ys == std::vector<int>{1, 3});
  Scene s = curves_scene(t, 0, ys);
  int series = 0;
  for (const auto& l : s.polylines) {
    if (!(l.color == palette::series(0) || l.color == palette::series(1)) || l.points.size() != 3)
      continue;
    ++series;
    for (Vec2 q : l.points) {
      CHECK(q.x >= -1e-12);
      CHECK(q.x <= kPlotWidth + 1e-12);
      CHECK(q.y >= -1e-12);
      CHECK(q.y <= kPlotHeight + 1e-12);
    }
  }
  CHECK(series == 2);
  CHECK_THROWS(parse_csv("a,b\n1,2,3\n", "bad.csv"));
}

TEST_CASE("trajectory: poses are read per link and interpolated in time") {
  Project p = three_link();
  std::string csv = "t,com_x,head_x,head_y,head_theta,mid_x,mid_y,mid_theta,tail_x,tail_y,tail_theta\n"
                    "0,0,0,0,3.1,-0.1,0,0,-0.2,0,0\n"
                    "1,0,1,2,-3.1,0.9,2,0,0.8,2,0\n";
  Trajectory tr = trajectory_from_csv(parse_csv(csv, "trajectory.csv"), p);
  auto q = tr.at(0.5);
  CHECK(q[0].x == Approx(0.5));
  CHECK(q[0].y == Approx(1.0));
  CHECK(std::abs(wrap_pi(q[0].theta - kPi)) < 1e-9);  // the short way round through pi
  CHECK(tr.at(5.0)[2].x == Approx(0.8));
  CHECK_THROWS(trajectory_from_csv(parse_csv("t,head_x\n0,1\n", "short.csv"), p));
}
