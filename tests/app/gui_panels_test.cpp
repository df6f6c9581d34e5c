// The workbench's live panels draw offscreen: the simulation plays and
// scrubs, the run monitor plots a run folder and notices new rows, the
// fabrication tab shows generated parts.
#include <imgui.h>

#include <catch2/catch.hpp>

#include "app/gui/offscreen_renderer.h"
#include "app/gui/workbench.h"
#include "engine/learn/policy_json.h"
#include "engine/scene/palette.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

const std::string kScales = test::scales_dir();

size_t count_near(const gui::Image& img, scene::Color c, int tolerance = 6) {
  size_t n = 0;
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4)
    if (std::abs(img.rgba[i] - c.r) + std::abs(img.rgba[i + 1] - c.g) +
            std::abs(img.rgba[i + 2] - c.b) <=
        tolerance)
      ++n;
  return n;
}

template <class Panel>
gui::Image draw_panel(gui::OffscreenRenderer& r, Panel panel) {
  return r.render_ui([&] {
    ImGui::SetNextWindowPos({0, 0});
    ImGui::SetNextWindowSize({static_cast<float>(r.width()), static_cast<float>(r.height())});
    ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoDecoration);
    panel();
    ImGui::End();
  });
}

}  // namespace

TEST_CASE("gui: the simulation tab plays the gait live and scrubs back") {
  gui::Workbench wb =
      gui::open_workbench(test::project_path("three_link_square_rearward.toml").string(), kScales);
  gui::OffscreenRenderer r(900, 600);
  r.render_ui([&] { gui::draw_workbench(wb); });
  REQUIRE(wb.simulation.run);
  CHECK(wb.simulation.run->sim_time() == 0.0);
  wb.simulation.run->set_playing(true);
  for (int i = 0; i < 30; ++i) r.render_ui([&] { gui::draw_workbench(wb); });
  CHECK(wb.simulation.run->sim_time() == Approx(0.5).margin(0.001));  // 30 frames of 1/60 s
  const LinkPose head = wb.simulation.run->frame(10).links[0];
  wb.simulation.run->scrub(10);
  wb.simulation.run->set_playing(false);
  gui::Image img = r.render_ui([&] { gui::draw_workbench(wb); });
  CHECK(wb.simulation.run->current().links[0] == head);
  CHECK(count_near(img, scene::palette::link_fill) > 500);
  // An edit rebuilds the model: the run restarts on the new project.
  wb.project.links[0].mass = 0.2;
  r.render_ui([&] { gui::draw_workbench(wb); });
  CHECK(wb.simulation.built_from.links[0].mass == 0.2);
  CHECK(wb.simulation.run->frame_count() == 1);
}

namespace {

// Pixels of any shade of the link colour (the 3D view shades faces).
size_t count_link_shades(const gui::Image& img) {
  const scene::Color c = scene::palette::link_fill;
  size_t n = 0;
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    const double k = img.rgba[i + 2] / double(c.b);
    n += k > 0.3 && std::abs(img.rgba[i] - k * c.r) < 6 && std::abs(img.rgba[i + 1] - k * c.g) < 6;
  }
  return n;
}

void write_policy(const fs::path& file, int observations, int actions, std::uint64_t seed) {
  ActorCritic ac = make_actor_critic(observations, actions, {8});
  Rng rng(seed);
  init_actor_critic(ac, rng);
  ObsNormalizer norm;
  norm.stats = RunningMeanStd(observations);
  const ActionScaling scaling =
      joint_limit_scaling(std::vector<double>(actions, -1.0), std::vector<double>(actions, 1.0));
  write_file_atomic(file, policy_json(ac, norm, scaling, nlohmann::json::array()).dump());
}

}  // namespace

TEST_CASE("gui: contact mode opens in the 3D view and the top view is one click away") {
  gui::Workbench wb =
      gui::open_workbench(test::project_path("three_link_square_contact.toml").string(), kScales);
  gui::OffscreenRenderer r(900, 600);
  gui::Image img = r.render_ui([&] { gui::draw_workbench(wb); });
  REQUIRE(wb.simulation.run);
  CHECK(gui::shows_3d(wb.simulation, wb.project));
  CHECK(count_link_shades(img) > 300);
  wb.simulation.view = 1;
  CHECK_FALSE(gui::shows_3d(wb.simulation, wb.project));
  img = r.render_ui([&] { gui::draw_workbench(wb); });
  CHECK(count_near(img, scene::palette::link_fill) > 300);
}

TEST_CASE("gui: point navigation runs a loaded policy live and draws the target") {
  const fs::path dir = test::temp_dir("gui_nav_policy");
  write_policy(dir / "policy.json", 12, 2,
               3);  // three links, two joints: 2*3 + 2*2 + 2 observations
  gui::Workbench wb = gui::open_workbench(test::project_path("three_link_nav.toml").string(),
                                          kScales, (dir / "policy.json").string());
  gui::OffscreenRenderer r(900, 600);
  r.render_ui([&] { gui::draw_workbench(wb); });
  REQUIRE(wb.simulation.run);
  CHECK(std::string(wb.simulation.run->controller()) == "policy");
  wb.simulation.run->set_playing(true);
  gui::Image img;
  for (int i = 0; i < 40; ++i) img = r.render_ui([&] { gui::draw_workbench(wb); });
  CHECK(wb.simulation.run->current().targets.size() == 1);
  CHECK(count_near(img, scene::palette::target, 30) > 20);
  // Another episode restarts the run from its own first target.
  const Vec2 first = wb.simulation.run->frame(0).targets.at(0);
  wb.simulation.episode = 4;
  r.render_ui([&] { gui::draw_workbench(wb); });
  REQUIRE(wb.simulation.run);
  CHECK(wb.simulation.run->options().episode == 4);
  CHECK_FALSE(wb.simulation.run->frame(0).targets.at(0) == first);
  // Another robot's policy is refused, naming the file; no simulation runs.
  write_policy(dir / "other.json", 10, 1, 4);
  wb.simulation.policy_file = (dir / "other.json").string();
  r.render_ui([&] { gui::draw_workbench(wb); });
  CHECK_FALSE(wb.simulation.run);
  CHECK(wb.simulation.build_error.find("other.json: the policy has 10 observations") !=
        std::string::npos);
  wb.simulation.policy_file.clear();
  r.render_ui([&] { gui::draw_workbench(wb); });
  REQUIRE(wb.simulation.run);
  CHECK(std::string(wb.simulation.run->controller()) == "zero actions (no policy)");
}

TEST_CASE("gui: the run monitor plots a run folder and picks up rows as they are written") {
  const fs::path dir = test::temp_dir("gui_run_monitor");
  write_file_atomic(dir / "curves.csv", "step,reward\n0,0\n1,1\n");
  gui::Workbench wb = gui::open_workbench(dir.string(), kScales);  // a folder opens the monitor
  REQUIRE(wb.run.folder);
  CHECK(wb.run.folder->curves.table->rows.size() == 2);
  gui::OffscreenRenderer r(900, 600);
  gui::Image img = draw_panel(r, [&] { gui::run_panel(wb.run); });
  CHECK(count_near(img, scene::palette::series(0), 30) > 100);
  write_file_atomic(dir / "curves.csv", "step,reward\n0,0\n1,1\n2,4\n");
  gui::poll_run(wb.run, 1e9);
  CHECK(wb.run.reloads == 1);
  CHECK(wb.run.folder->curves.table->rows.size() == 3);
}

TEST_CASE(
    "gui: the run monitor opens a batch folder: its curves with their bands and its reports") {
  const fs::path dir = test::temp_dir("gui_batch_monitor");
  write_file_atomic(
      dir / "curves.csv",
      "project,method,round,control_steps,speed_m_s_mean,speed_m_s_std,seeds\n"
      "robot_i_nav,trust_region,0,2048,0.01,0.005,3\nrobot_i_nav,trust_region,1,4096,0.05,0.01,3\n"
      "robot_i_nav,fixed_rl,0,2048,0.02,0.01,3\nrobot_i_nav,fixed_rl,1,4096,0.04,0.02,3\n");
  write_file_atomic(dir / "summary.md", "# Batch fig6\n\n| method | runs |\n");
  write_file_atomic(dir / "significance.md",
                    "# Batch fig6: trust_region against every other method\n");
  gui::Workbench wb = gui::open_workbench(dir.string(), kScales);
  REQUIRE(wb.run.folder);
  CHECK(wb.run.folder->batch_summary.text.find("# Batch fig6") == 0);
  CHECK(wb.run.folder->significance.text.find("against every other method") != std::string::npos);
  gui::OffscreenRenderer r(900, 700);
  gui::Image img = draw_panel(r, [&] { gui::run_panel(wb.run); });
  CHECK(count_near(img, scene::palette::series(0), 30) > 100);  // trust_region's line and band
  CHECK(count_near(img, scene::palette::series(1), 30) > 100);  // fixed_rl's
}

TEST_CASE("gui: the fabrication tab shows the generated chassis") {
  gui::Workbench wb =
      gui::open_workbench(test::project_path("five_link_fab.toml").string(), kScales);
  gui::preview_project(wb.fabrication, wb.project, wb.scales);
  INFO(wb.fabrication.status);
  REQUIRE_FALSE(wb.fabrication.parts.empty());
  gui::OffscreenRenderer r(600, 400);
  gui::Image img =
      draw_panel(r, [&] { gui::fabrication_panel(wb.fabrication, wb.project, wb.scales, true); });
  size_t chassis = 0;
  for (double k : {0.4, 0.55, 0.7, 0.85, 1.0}) {
    const scene::Color c = scene::palette::chassis;
    chassis += count_near(img,
                          {static_cast<std::uint8_t>(c.r * k), static_cast<std::uint8_t>(c.g * k),
                           static_cast<std::uint8_t>(c.b * k), 255},
                          25);
  }
  CHECK(chassis > 500);
}

TEST_CASE("gui: the editor shows the fields of the project's task, and an edit through one lands in the saved file") {
  gui::Workbench wb = gui::open_workbench(test::project_path("robot_s_push_cube.toml").string(), kScales);
  std::vector<gui::EditorField> fields = gui::task_field_list(wb.project);
  auto find = [&](const std::string& label) -> const gui::EditorField* {
    for (const gui::EditorField& f : fields)
      if (label == f.label) return &f;
    return nullptr;
  };
  const gui::EditorField* radius = find("zone radius m");
  REQUIRE(radius);
  CHECK(radius->value == &wb.project.task.delivery.zone_radius);
  REQUIRE(find("zone m (head frame)"));
  CHECK(find("line angle deg") == nullptr);  // a point-navigation field
  *radius->value = 0.21;
  *find("object spin +- deg")->value = 0.5;
  const fs::path file = test::temp_dir("gui_task_fields") / "edited.toml";
  wb.save_path = file.string();
  gui::save(wb);
  INFO(wb.status);
  const gui::Workbench back = gui::open_workbench(file.string(), kScales);
  CHECK(back.project.task.delivery.zone_radius == 0.21);
  CHECK(back.project.task.delivery.object_spin == Approx(0.5));
  // The editor draws them (and the simulation fields) without a fault.
  gui::OffscreenRenderer r(900, 600);
  r.render_ui([&] { gui::draw_workbench(wb); });

  // Point navigation: the line angle shows only for line targets.
  gui::Workbench nav = gui::open_workbench(test::project_path("three_link_track.toml").string(), kScales);
  fields = gui::task_field_list(nav.project);
  REQUIRE(find("line angle deg"));
  nav.project.task.targets = TargetPattern::random;
  fields = gui::task_field_list(nav.project);
  CHECK(find("line angle deg") == nullptr);
  CHECK(find("arrival radius m"));
  CHECK(gui::simulation_field_list(nav.project).front().value == &nav.project.sim.time_step);
}

TEST_CASE("gui: a batch folder lists its runs with their states, opens one and goes back") {
  const fs::path dir = test::temp_dir("gui_batch_runs");
  write_file_atomic(
      dir / "sweep.toml",
      "[batch]\nname = \"study\"\ncommand = \"codesign\"\nprojects = [\"../robot_i_nav.toml\"]\n"
      "methods = [\"trust_region\", \"fixed_rl\"]\nseeds = [1, 2]\n");
  const fs::path run = dir / "runs" / "robot_i_nav" / "fixed_rl_s1";
  write_file_atomic(run / "run.json", "{\"finished\": true, \"wall_seconds\": 600.0}");
  write_file_atomic(run / "eval.json", "{\"speed_m_s\": 0.11}");
  write_file_atomic(run / "curves.csv", "step,reward\n0,0\n1,1\n");
  gui::Workbench wb = gui::open_workbench(dir.string(), kScales);
  // Save never writes into the batch folder.
  CHECK(fs::path(wb.save_path).parent_path() != dir);
  REQUIRE(wb.run.batch);
  CHECK(wb.run.batch->runs.size() == 4);
  CHECK(wb.run.batch->count(RunState::finished) == 1);
  CHECK(wb.run.folder->missing() ==
        std::vector<std::string>{"summary.md", "curves.csv", "significance.md"});
  gui::OffscreenRenderer r(900, 600);
  draw_panel(r, [&] { gui::run_panel(wb.run); });
  // A run that starts meanwhile shows up at the next batch poll.
  write_file_atomic(dir / "runs" / "robot_i_nav" / "trust_region_s2" / "checkpoint.json", "{}");
  gui::poll_run(wb.run, 1e9);
  CHECK(wb.run.batch->count(RunState::partial) == 1);
  gui::open_batch_run(wb.run, 2);  // fixed_rl seed 1
  CHECK(wb.run.folder->dir() == run);
  CHECK(wb.run.parent_batch == dir.string());
  REQUIRE(wb.run.folder->curves.table);
  CHECK_FALSE(wb.run.batch);
  gui::Image img = draw_panel(r, [&] { gui::run_panel(wb.run); });
  CHECK(count_near(img, scene::palette::series(0), 30) > 100);  // the run's own curve
  gui::open_run(wb.run, wb.run.parent_batch);
  REQUIRE(wb.run.batch);
  CHECK(wb.run.parent_batch.empty());
}
