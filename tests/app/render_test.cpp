// `squama render` draws real pictures: read the PNGs back and find the robot,
// the chart lines and the graph nodes where the scene puts them.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "engine/io/trajectory.h"
#include "engine/model/rest_pose.h"
#include "engine/parsing/project_reader.h"
#include "engine/problem/live_run.h"
#include "engine/scene/curves_scene.h"
#include "engine/scene/friction_chart.h"
#include "engine/scene/palette.h"
#include "engine/scene/robot3d_scene.h"
#include "engine/scene/robot_scene.h"
#include "engine/scene/run_scenes.h"
#include "engine/scene/topology_scene.h"
#include "engine/scene/view.h"
#include "png_probe.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

using test::load_png;
using test::Png;

const std::string kProject = test::project_path("three_link_square_rearward.toml").string();

Png render(const std::string& args, const fs::path& out) {
  auto r = test::run_squama("render '" + kProject + "' " + args + " --out '" + out.string() + "'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  return load_png(out);
}

}  // namespace

TEST_CASE("render: simulation view shows every link of the rest pose where the view puts it") {
  fs::path dir = test::temp_dir("render_sim");
  Png png = render("--view simulation --width 640 --height 480", dir / "sim.png");
  CHECK(png.width == 640);
  CHECK(png.height == 480);
  CHECK(png.distinct_colours() > 10);
  Project p = read_project(kProject, test::shipped_scales());
  std::vector<LinkPose> poses = rest_poses(p);
  scene::View view = scene::fit_view(scene::scene_from_poses(p, poses), 640, 480);
  for (const LinkPose& q : poses)
    CHECK(png.near(view.to_pixel(q.origin()), scene::palette::link_fill, 0, 6));
  // ... and not far outside the robot: 0.1 m ahead of the head is ground.
  CHECK_FALSE(png.near(view.to_pixel({0.1, 0.0}), scene::palette::link_fill, 0, 6));
}

TEST_CASE(
    "render: the 3D simulation view of a contact-mode project shows each link where the camera "
    "puts it") {
  const std::string contact = test::project_path("three_link_square_contact.toml").string();
  fs::path dir = test::temp_dir("render_sim3d");
  auto r = test::run_squama("render '" + contact +
                            "' --view simulation3d --time 0.5 --width 640 --height 480 --out '" +
                            (dir / "sim3d.png").string() + "'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  Png png = load_png(dir / "sim3d.png");
  Project p = read_project(contact, test::shipped_scales());
  SimModel model(p, test::shipped_scales());
  LiveRun live(model);
  live.simulate_to(0.5);
  const std::vector<LinkPose3>& bodies = live.current().bodies;
  const scene::Scene s = scene::robot3d_scene(p, bodies, {});
  const scene::OrbitProjection cam = scene::robot3d_camera(p, bodies, {});
  const scene::View view = scene::fit_view(s, 640, 480);
  const auto link_shade = [](int red, int green, int blue) {
    const double k = blue / double(scene::palette::link_fill.b);
    return k > 0.3 && std::abs(red - k * scene::palette::link_fill.r) < 6 &&
           std::abs(green - k * scene::palette::link_fill.g) < 6;
  };
  for (size_t i = 0; i < bodies.size(); ++i) {
    Vec2 q;
    REQUIRE(cam.project(bodies[i].to_world({0, 0, 0.5 * p.links[i].height}), q));
    INFO("link " << i);
    CHECK(png.near_if(view.to_pixel(q), 1, link_shade));
  }
  // The robot is small in the middle of the ground: the corners are not link-coloured.
  CHECK_FALSE(png.near_if({4, 4}, 3, link_shade));
}

TEST_CASE("render: friction view draws the raw profile through its radar points") {
  fs::path dir = test::temp_dir("render_friction");
  Png png = render("--view friction", dir / "friction.png");
  CHECK(png.width == 800);
  CHECK(png.height == 600);
  Project p = read_project(kProject, test::shipped_scales());
  scene::Scene s = scene::friction_charts_scene(p, test::shipped_scales());
  scene::View view = scene::fit_view(s, 800, 600);
  scene::Scene one = scene::friction_chart_scene(test::shipped_scales().at("rearward"), 0.0);
  Vec2 shift = s.extent.min - one.extent.min;  // the first chart's placement
  const ScaleType& rear = test::shipped_scales().at("rearward");
  for (int k = 0; k < 8; ++k) {
    Vec2 at = view.to_pixel(scene::radar_point(rear.mu[k], k, 0.0) + shift);
    CHECK(png.near(at, scene::palette::raw_profile));
  }
  CHECK(png.near(view.to_pixel(shift), scene::palette::scale_axis,
                 4));  // the axis arrow starts at the centre
}

TEST_CASE("render: topology view draws one node per link") {
  fs::path dir = test::temp_dir("render_topology");
  Png png = render("--view topology --width 500 --height 300", dir / "topology.png");
  CHECK(png.width == 500);
  Project p = read_project(kProject, test::shipped_scales());
  scene::Scene s = scene::topology_scene(p);
  scene::View view = scene::fit_view(s, 500, 300);
  for (Vec2 at : scene::topology_layout(p))
    CHECK(png.near(view.to_pixel(at), scene::palette::node_fill, 0, 6));
}

TEST_CASE("render: curves view plots the CSV's numeric columns") {
  fs::path dir = test::temp_dir("render_curves");
  std::ofstream(dir / "log.csv") << "step,reward,loss\n0,0,1\n1,1,0.5\n2,4,0.25\n3,9,0.125\n";
  Png png = render("--view curves --csv '" + (dir / "log.csv").string() + "'", dir / "curves.png");
  CsvTable t = read_csv((dir / "log.csv").string());
  // One chart per column, each on its own axes: reward above, loss below.
  scene::View view = scene::fit_view(scene::run_curves_scene(t), 800, 600);
  const scene::ChartAxes reward = scene::chart_axes(t, 0, {1}), loss = scene::chart_axes(t, 0, {2});
  CHECK(reward.y_hi == 10);
  CHECK(loss.y_hi == 1);  // not squashed by the other column's range
  CHECK(png.near(view.to_pixel(reward.to_chart(2, 4) + scene::run_curves_offset(0, 2)),
                 scene::palette::series(0)));
  CHECK(png.near(view.to_pixel(loss.to_chart(1, 0.5) + scene::run_curves_offset(1, 2)),
                 scene::palette::series(1)));
  CHECK(png.near(view.to_pixel(loss.to_chart(3, 0.125) + scene::run_curves_offset(1, 2)),
                 scene::palette::series(1)));
}

TEST_CASE("render: a trajectory gives frame sequences and an animated GIF") {
  fs::path dir = test::temp_dir("render_frames");
  std::ofstream(dir / "trajectory.csv") << "t,com_x,com_y,heading_rad,neck,waist,head_x,head_y,"
                                           "head_theta,mid_x,mid_y,mid_theta,tail_x,"
                                           "tail_y,tail_theta\n"
                                           "0,-0.1,0,0,0,0,0,0,0,-0.1,0,0,-0.2,0,0\n"
                                           "1,0,0,0,0,0,0.1,0,0,0,0,0,-0.1,0,0\n";
  std::string traj = " --trajectory '" + (dir / "trajectory.csv").string() + "'";
  auto seq = test::run_squama("render '" + kProject +
                              "' --view simulation --frames 3 --width 64 --height 48" + traj +
                              " --out '" + (dir / "seq").string() + "'");
  INFO(seq.output);
  CHECK(seq.exit_code == 0);
  CHECK(fs::exists(dir / "seq" / "frame_0002.png"));
  auto gif = test::run_squama("render '" + kProject +
                              "' --view simulation --frames 4 --width 64 --height 48" + traj +
                              " --out '" + (dir / "walk.gif").string() + "'");
  CHECK(gif.exit_code == 0);
  std::ifstream in(dir / "walk.gif", std::ios::binary);
  std::string head(6, '\0');
  in.read(head.data(), 6);
  CHECK(head == "GIF89a");
  // Decoded independently (stb_image): 4 frames of 64 x 48 at the default 10
  // frames per second, and the robot moves between the first and the last.
  const test::Gif g = test::load_gif(dir / "walk.gif");
  REQUIRE(g.frames.size() == 4);
  CHECK(g.width == 64);
  CHECK(g.height == 48);
  for (int d : g.delays_ms) CHECK(d == 100);
  INFO("pixels changed between frames 0 and 3: " << g.changed_pixels(0, 3));
  CHECK(g.changed_pixels(0, 3) > 20);
  CHECK(g.frames[0].distinct_colours() > 2);
  // At t = 0.5 s the head has moved 0.05 m forward: the view follows the trajectory.
  Png half = render("--view simulation --time 0.5" + traj, dir / "t.png");
  Project p = read_project(kProject, test::shipped_scales());
  Trajectory tr = trajectory_from_csv(read_csv((dir / "trajectory.csv").string()), p);
  scene::RobotOverlay overlay;
  overlay.traces.push_back(tr.path(0));
  scene::View view = scene::fit_view(scene::scene_from_poses(p, tr.at(0.5), overlay), 800, 600);
  for (const LinkPose& q : tr.at(0.5))
    CHECK(half.near(view.to_pixel(q.origin()), scene::palette::link_fill, 0, 6));
  CHECK(half.near(view.to_pixel({0.05 + 0.0475, 0}), scene::palette::link_fill, 0,
                  6));  // head front edge
  CHECK_FALSE(half.near(view.to_pixel({0.05 + 0.06, 0}), scene::palette::link_fill, 0, 6));
}

TEST_CASE("render: bad views and missing inputs are user errors") {
  CHECK(test::run_squama("render '" + kProject + "' --view nope --out /tmp/x.png").exit_code == 2);
  auto r = test::run_squama("render '" + kProject + "' --view curves --out /tmp/x.png");
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("--csv") != std::string::npos);
  CHECK(test::run_squama("render '" + kProject + "' --view friction --frames 3 --out /tmp/squama_x")
            .exit_code == 2);
}
