#include "app/gui/view_inputs.h"

#include <fmt/format.h>

#include <filesystem>

#include "engine/io/data_dir.h"
#include "engine/io/design_file.h"
#include "engine/io/did_you_mean.h"
#include "engine/io/project_reader.h"
#include "engine/model/rest_pose.h"
#include "engine/scene/curves_scene.h"
#include "engine/scene/friction_chart.h"
#include "engine/scene/robot_scene.h"
#include "engine/scene/topology_scene.h"
#include "engine/util/user_error.h"

namespace squama::gui {

namespace fs = std::filesystem;

ViewInputs load_view_inputs(const ViewRequest& q) {
  ViewInputs in{q, ScaleLibrary::load(scales_dir_or_default(q.scales_dir)), {}, {}, {}};
  fs::path project_file = q.source;
  std::string trajectory = q.trajectory_file;
  if (fs::is_directory(project_file)) {
    fs::path dir = project_file;
    project_file = dir / "project.toml";
    if (!fs::exists(project_file))
      throw UserError(q.source + ": a run directory must hold project.toml (the project as run)");
    if (trajectory.empty() && fs::exists(dir / "trajectory.csv") && q.view == "simulation")
      trajectory = (dir / "trajectory.csv").string();
  }
  in.project = read_project(project_file.string(), in.scales);
  if (!q.design_file.empty())
    in.project.design.orientation = read_design_file(q.design_file, in.project);
  if (!trajectory.empty()) in.trajectory = trajectory_from_csv(read_csv(trajectory), in.project);
  if (q.view == "curves") {
    if (q.csv_file.empty()) throw UserError("--view curves needs --csv FILE");
    in.csv = read_csv(q.csv_file);
  }
  if (!q.link.empty() && in.project.link_index(q.link) < 0) {
    std::vector<std::string> names;
    for (const auto& l : in.project.links) names.push_back(l.name);
    throw UserError(fmt::format("--link: no link named '{}'{}; links: {}", q.link,
                                did_you_mean(q.link, names), quoted_list(names)));
  }
  return in;
}

scene::Scene simulation_scene(const ViewInputs& in, double t) {
  const Project& p = in.project;
  scene::RobotOverlay overlay;
  if (!in.trajectory) {
    overlay.title = p.name + " at rest";
    return scene::scene_from_poses(p, rest_poses(p), overlay);
  }
  overlay.title = fmt::format("{}  t = {:.2f} s", p.name, t);
  overlay.traces.push_back(in.trajectory->path(0));
  return scene::scene_from_poses(p, in.trajectory->at(t), overlay);
}

scene::Scene view_scene(const ViewInputs& in) {
  const std::string& view = in.request.view;
  if (view == "friction")
    return scene::friction_charts_scene(in.project, in.scales, in.project.link_index(in.request.link));
  if (view == "topology") return scene::topology_scene(in.project);
  if (view == "simulation")
    return simulation_scene(in, in.request.time.value_or(in.trajectory ? in.trajectory->start() : 0.0));
  if (view == "curves") {
    const CsvTable& t = *in.csv;
    return scene::curves_scene(t, 0, scene::numeric_columns_except(t, 0), in.request.csv_file);
  }
  throw UserError(fmt::format("unknown view '{}' (views: friction, topology, simulation, curves)", view));
}

}  // namespace squama::gui
