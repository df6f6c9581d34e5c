// `squama grid PROJECT --step-deg S --out DIR [--resume] [--workers N]`: the
// dense-grid reference of a frozen-control project (engine/design/design_grid.h):
// grid.csv, best_design.json, grid.json and heatmap.png.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/engine_option.h"
#include "app/gui/image.h"
#include "app/gui/offscreen_renderer.h"
#include "engine/design/design_grid.h"
#include "engine/design/design_table.h"
#include "engine/io/data_dir.h"
#include "engine/learn/rollout.h"
#include "engine/parsing/project_reader.h"
#include "engine/scene/grid_heatmap.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"

namespace squama::app {

namespace fs = std::filesystem;

void add_grid_command(CLI::App& app) {
  struct Options {
    std::string project, out, scales_dir, engine;
    double step_deg = 30.0;
    int workers = 0;
    bool resume = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("grid",
                                     "Score every design on a grid of the free links' orientations "
                                     "(frozen control): the global reference");
  cmd->add_option("project", o->project, "Project TOML file ([task] type = \"open_loop\")")
      ->required();
  cmd->add_option("--step-deg", o->step_deg, "Grid step, deg (must divide 360)")
      ->capture_default_str();
  cmd->add_option("--workers", o->workers,
                  "Simulation threads (0 = cores; results do not depend on it)");
  cmd->add_option("--out", o->out, "Output directory")->transform(output_path())->required();
  cmd->add_flag("--resume", o->resume, "Continue from OUT/grid.csv");
  cmd->add_option("--scales", o->scales_dir, "Scale library directory");
  add_engine_option(cmd, o->engine);
  cmd->callback([o] {
    const ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(o->scales_dir));
    Project p = read_project(o->project, scales);
    apply_engine_option(o->engine, p);
    const ObjectiveFactory objective = open_loop_objective(p, scales);
    GridOptions g;
    g.step = deg_to_rad(o->step_deg);
    g.workers = o->workers > 0 ? o->workers : default_workers();
    g.out_dir = o->out;
    g.resume = o->resume;
    g.progress = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
    const GridResult r = run_grid(p, objective, g);
    const fs::path out(o->out);
    const std::vector<double>& best = r.designs[static_cast<size_t>(std::max(0L, r.best))];
    const std::string label = objective_label(p);
    std::vector<double> best_deg = to_degrees(best);
    for (double& d : best_deg)
      d = std::round(d * 1e9) / 1e9;  // grid points: 120, not 119.99999999999999
    nlohmann::json best_json = {
        {"orientation_deg", best_deg},
        {"orientation_rad", best},
        {"score", r.best >= 0 ? r.scores[static_cast<size_t>(r.best)] : 0.0},
        {"objective", label},
        {"grid_index", r.best}};
    write_file_atomic(out / "best_design.json", best_json.dump(2) + "\n");
    long diverged = 0;
    for (double s : r.scores) diverged += std::isfinite(s) ? 0 : 1;
    const nlohmann::json summary = {
        {"project", o->project},     {"step_deg", o->step_deg}, {"designs", r.designs.size()},
        {"scored", r.scores.size()}, {"diverged", diverged},    {"objective", label},
        {"best", best_json}};
    write_file_atomic(out / "grid.json", summary.dump(2) + "\n");
    gui::OffscreenRenderer renderer(900, 650);
    gui::write_png(
        renderer.render(scene::grid_heatmap_scene(p, r.designs, r.scores, r.best, g.step, label)),
        out / "heatmap.png");
    fmt::print("grid of {} designs at {:g} deg: best {} = {:.6g} at {} deg\n", r.designs.size(),
               o->step_deg, label, best_json["score"].get<double>(), degrees_text(best, 0));
    fmt::print("wrote {}/grid.csv, best_design.json, grid.json, heatmap.png\n", o->out);
  });
}

}  // namespace squama::app
