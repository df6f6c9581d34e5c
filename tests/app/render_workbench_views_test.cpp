// `squama render` for the workbench's newer views: a live-simulated frame, a
// run folder's charts and the fabricated parts, each checked in the PNG.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/io/run_folder.h"
#include "engine/model/rest_pose.h"
#include "engine/parsing/project_reader.h"
#include "engine/scene/curves_scene.h"
#include "engine/scene/live_scene.h"
#include "engine/scene/palette.h"
#include "engine/scene/run_scenes.h"
#include "engine/scene/view.h"
#include "png_probe.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

const ScaleLibrary& library() {
  return test::shipped_scales();
}

const std::string kProject = test::project_path("three_link_square_rearward.toml").string();
const std::string kRun = test::data_path("runs/tiny_run").string();

test::Png render(const std::string& source, const std::string& args, const fs::path& out) {
  auto r = test::run_squama("render '" + source + "' " + args + " --out '" + out.string() + "'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  return test::load_png(out);
}

// A shade of the chassis colour, as flat shading makes it (35%..100% of it).
bool chassis_shade(int r, int g, int b) {
  const scene::Color c = scene::palette::chassis;
  const double k = r / double(c.r);
  return k > 0.3 && k <= 1.01 && std::abs(g - k * c.g) < 12 && std::abs(b - k * c.b) < 12;
}

}  // namespace

TEST_CASE(
    "render: --time without a trajectory simulates the gait and draws links at the simulated "
    "centres") {
  fs::path dir = test::temp_dir("render_live");
  test::Png png = render(kProject, "--view simulation --time 2", dir / "t2.png");
  Project p = read_project(kProject, library());
  SimModel model(p, library());
  LiveRun run(model);
  scene::Scene s = scene::live_scene_at(run, 2.0);
  REQUIRE(run.sim_time() == Approx(2.0));
  scene::View view = scene::fit_view(s, 800, 600);
  const std::vector<LinkPose> rest = rest_poses(p);
  double moved = 0.0;
  for (size_t i = 0; i < rest.size(); ++i) {
    const LinkPose& q = run.current().links[i];
    moved = std::max(moved, norm(q.origin() - rest[i].origin()));
    CHECK(png.near(view.to_pixel(q.origin()), scene::palette::link_fill, 0, 6));
  }
  CHECK(moved > 0.03);  // m: the frame is not the rest pose
  // Friction arrows and the COM path are in the picture.
  bool force = false;
  for (const auto& f : run.current().forces)
    force = force || png.near(view.to_pixel(f.at + scene::force_arrow_scale(p) * f.force),
                              scene::palette::force, 3);
  CHECK(force);
  CHECK(png.near(view.to_pixel(run.frame(1).com), scene::palette::trace, 2));
}

TEST_CASE("render: --frames without a trajectory renders a live simulation as a GIF") {
  fs::path dir = test::temp_dir("render_live_gif");
  auto r =
      test::run_squama("render '" + kProject +
                       "' --view simulation --time 1 --frames 5 --width 80 --height 60 --out '" +
                       (dir / "walk.gif").string() + "'");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  // Decoded independently (stb_image): 5 frames of 80 x 60, each a picture
  // (more than the background), and the simulated robot moves across them.
  const test::Gif g = test::load_gif(dir / "walk.gif");
  REQUIRE(g.frames.size() == 5);
  CHECK(g.width == 80);
  CHECK(g.height == 60);
  for (const test::Png& f : g.frames) CHECK(f.distinct_colours() > 2);
  INFO("pixels changed between the first and the last frame: " << g.changed_pixels(0, 4));
  CHECK(g.changed_pixels(0, 4) > 20);
}

TEST_CASE("render: a run folder's curves.csv and design history") {
  fs::path dir = test::temp_dir("render_run");
  test::Png curves = render(kRun, "--view curves", dir / "curves.png");
  CsvTable t = read_csv(kRun + "/curves.csv");
  scene::View view = scene::fit_view(scene::run_curves_scene(t), 800, 600);
  scene::ChartAxes axes = scene::chart_axes(t, 0, {1});
  const int charts = static_cast<int>(scene::numeric_columns_except(t, 0).size());
  CHECK(curves.near(view.to_pixel(axes.to_chart(6000, 0.9) + scene::run_curves_offset(0, charts)),
                    scene::palette::series(0)));

  test::Png history = render(kRun, "--view history --height 900", dir / "history.png");
  CsvTable h = read_csv(kRun + "/design_history.csv");
  scene::View hv = scene::fit_view(scene::design_history_scene(h), 800, 900);
  scene::ChartAxes deg = scene::chart_axes(h, 0, orientation_columns(h));
  CHECK(history.near(hv.to_pixel(deg.to_chart(2, -25)), scene::palette::series(1)));  // mid_deg
  scene::ChartAxes tr = scene::chart_axes(h, 0, {5});
  CHECK(history.near(hv.to_pixel(tr.to_chart(3, 576) + Vec2{0, -2 * scene::kChartStride}),
                     scene::palette::series(0)));

  auto missing = test::run_squama("render '" + dir.string() + "' --view curves --out '" +
                                  (dir / "x.png").string() + "'");
  CHECK(missing.exit_code == 2);
  CHECK(missing.output.find("curves.csv") != std::string::npos);
}

TEST_CASE(
    "render: the fabrication view shows the chassis, from a project and from a fabricate folder") {
  fs::path dir = test::temp_dir("render_fab");
  const std::string fab_project = test::project_path("five_link_fab.toml").string();
  test::Png png =
      render(fab_project, "--view fabrication --width 400 --height 300", dir / "fab.png");
  CHECK(png.distinct_colours() > 20);
  CHECK(png.near_if({200, 150}, 30, chassis_shade));
  auto fab =
      test::run_squama("fabricate '" + fab_project + "' --out '" + (dir / "parts").string() + "'");
  REQUIRE(fab.exit_code == 0);
  test::Png from_dir = render((dir / "parts").string(),
                              "--view fabrication --width 400 --height 300", dir / "dir.png");
  CHECK(from_dir.near_if({200, 150}, 30, chassis_shade));
  CHECK(test::run_squama("render '" + dir.string() + "' --view fabrication --out '" +
                         (dir / "y.png").string() + "'")
            .exit_code == 2);
}
