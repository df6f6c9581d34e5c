#include "app/gui/view_inputs.h"

#include <fmt/format.h>

#include <filesystem>

#include "engine/io/data_dir.h"
#include "engine/io/design_file.h"
#include "engine/io/did_you_mean.h"
#include "engine/io/run_folder.h"
#include "engine/model/rest_pose.h"
#include "engine/parsing/project_reader.h"
#include "engine/problem/navigation_problem.h"
#include "engine/scene/friction_chart.h"
#include "engine/scene/live_scene.h"
#include "engine/scene/robot3d_scene.h"
#include "engine/scene/robot_scene.h"
#include "engine/scene/run_scenes.h"
#include "engine/scene/topology_scene.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"
#include "fabrication/fabrication_preview.h"

namespace squama::gui {

namespace fs = std::filesystem;

namespace {

bool needs_project(const std::string& view) {
  return view != "curves" && view != "history";
}

// The CSV a chart view plots: --csv, else the run directory's file.
CsvTable chart_csv(const ViewRequest& q) {
  std::string file = q.csv_file;
  if (file.empty()) {
    const std::string name = q.view == "curves" ? "curves.csv" : "design_history.csv";
    if (!fs::is_directory(q.source))
      throw UserError(
          fmt::format("--view {} needs --csv FILE (or a run directory holding {})", q.view, name));
    file = (fs::path(q.source) / name).string();
    if (!fs::exists(file))
      throw UserError(
          fmt::format("{}: no {} in this run directory (give --csv FILE)", q.source, name));
  }
  return parse_growing_csv(read_file(file), file);
}

bool is_fabrication_dir(const fs::path& dir) {
  return fs::is_directory(dir) &&
         (fs::exists(dir / "assembly.3mf") || fs::is_directory(dir / "stl"));
}

}  // namespace

ViewInputs load_view_inputs(const ViewRequest& q) {
  ViewInputs in{q, ScaleLibrary::load(scales_dir_or_default(q.scales_dir)), {}, {}, {}, {}, {}, {}};
  if (!needs_project(q.view)) {
    in.csv = chart_csv(q);
    return in;
  }
  if (q.view == "fabrication" && is_fabrication_dir(q.source)) {
    in.meshes = fab::read_fabrication_dir(q.source);
    return in;
  }
  fs::path project_file = q.source;
  std::string trajectory = q.trajectory_file;
  if (fs::is_directory(project_file)) {
    fs::path dir = project_file;
    project_file = dir / "project.toml";
    if (!fs::exists(project_file))
      throw UserError(q.source + ": a run directory must hold project.toml (the project as run)");
    if (trajectory.empty() && fs::exists(dir / "trajectory.csv") && is_simulation_view(q.view))
      trajectory = (dir / "trajectory.csv").string();
    if (q.policy_file.empty() && fs::exists(dir / "policy.json"))
      in.policy_file = (dir / "policy.json").string();
  }
  if (!q.policy_file.empty()) in.policy_file = q.policy_file;
  in.project = read_project(project_file.string(), in.scales);
  if (!q.design_file.empty())
    in.project.design.orientation = read_design_file(q.design_file, in.project);
  if (!trajectory.empty()) in.trajectory = trajectory_from_csv(read_csv(trajectory), in.project);
  if (!in.policy_file.empty()) {
    if (!is_policy_task(in.project.task.type))
      throw UserError(
          fmt::format("--policy: {} has no point_navigation or delivery task to run a policy on",
                      in.project.source_file));
    in.policy = navigation_policy_rule(load_policy(in.policy_file), in.project, in.policy_file);
  }
  if (q.view == "fabrication") in.meshes = fab::generate_assembly(in.project, in.scales);
  if (!q.link.empty() && in.project.link_index(q.link) < 0) {
    std::vector<std::string> names;
    for (const auto& l : in.project.links) names.push_back(l.name);
    throw UserError(fmt::format("--link: no link named '{}'{}; links: {}", q.link,
                                did_you_mean(q.link, names), quoted_list(names)));
  }
  return in;
}

SimulationFrames::SimulationFrames(const ViewInputs& in) : in_(in) {
  if (in.trajectory) return;
  model_ = std::make_unique<SimModel>(in.project, in.scales);
  LiveRunOptions options;
  options.seed = in.request.seed;
  options.episode = in.request.episode;
  run_ = std::make_unique<LiveRun>(*model_, options, in.policy);
}

SimulationFrames::~SimulationFrames() = default;

double SimulationFrames::start() const {
  return in_.trajectory ? in_.trajectory->start() : 0.0;
}

double SimulationFrames::end() const {
  if (in_.trajectory) return in_.trajectory->end();
  return in_.request.time.value_or(in_.project.sim.duration);
}

scene::Scene SimulationFrames::at(double t) {
  const Project& p = in_.project;
  scene::RobotOverlay overlay;
  if (in_.trajectory) {
    overlay.title = fmt::format("{}  t = {:.2f} s", p.name, t);
    overlay.traces.push_back(in_.trajectory->path(0));
    const std::vector<LinkPose> poses = in_.trajectory->at(t);
    overlay.objects = in_.trajectory->objects_at(t);
    if (in_.request.view == "simulation3d")
      return scene::robot3d_scene(p, scene::upright_bodies(p, poses), overlay);
    return scene::scene_from_poses(p, poses, overlay);
  }
  scene::Scene s = in_.request.view == "simulation3d" ? scene::live_scene3d_at(*run_, t, {})
                                                      : scene::live_scene_at(*run_, t);
  if (!run_->error().empty())
    throw UserError(fmt::format("{}: simulating to t = {} s: {}", p.source_file, t, run_->error()));
  return s;
}

scene::Scene simulation_scene(const ViewInputs& in, double t) {
  if (!in.trajectory && t <= 0) {
    scene::RobotOverlay overlay;
    overlay.title = in.project.name + " at rest";
    if (in.request.view == "simulation3d")
      return scene::robot3d_scene(
          in.project, scene::upright_bodies(in.project, rest_poses(in.project)), overlay);
    return scene::scene_from_poses(in.project, rest_poses(in.project), overlay);
  }
  return SimulationFrames(in).at(t);
}

scene::Scene view_scene(const ViewInputs& in) {
  const std::string& view = in.request.view;
  if (view == "friction")
    return scene::friction_charts_scene(in.project, in.scales,
                                        in.project.link_index(in.request.link));
  if (view == "topology") return scene::topology_scene(in.project);
  if (is_simulation_view(view))
    return simulation_scene(in,
                            in.request.time.value_or(in.trajectory ? in.trajectory->start() : 0.0));
  if (view == "curves") return scene::run_curves_scene(*in.csv);
  if (view == "history") return scene::design_history_scene(*in.csv);
  if (view == "fabrication") {
    std::vector<fab::NamedMesh> parts = in.meshes;
    if (!in.request.link.empty()) parts = fab::parts_of_link(in.project, in.request.link, parts);
    if (in.request.explode_mm > 0) parts = fab::exploded(std::move(parts), in.request.explode_mm);
    return scene::orbit_scene(
        fab::preview_parts(parts), {},
        in.project.name.empty() ? in.request.source : in.project.name + " (fabricated parts)");
  }
  throw UserError(fmt::format("unknown view '{}' (views: {})", view, kViewNames));
}

}  // namespace squama::gui
