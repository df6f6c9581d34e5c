// `squama robustness PROJECT [--design FILE] --perturb-deg D --trials N --out DIR`:
// the frozen-gait design under manufacturing error (engine/design/robustness.h):
// robustness.json, trials.csv and histogram.png.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/engine_option.h"
#include "app/gui/image.h"
#include "app/gui/offscreen_renderer.h"
#include "engine/design/robustness.h"
#include "engine/io/data_dir.h"
#include "engine/io/design_file.h"
#include "engine/learn/rollout.h"
#include "engine/parsing/project_reader.h"
#include "engine/scene/histogram_scene.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"

namespace squama::app {

namespace fs = std::filesystem;

void add_robustness_command(CLI::App& app) {
  struct Options {
    std::string project, design, out, scales_dir, engine;
    double perturb_deg = 10.0;
    int trials = 100;
    std::uint64_t seed = 0;
    int workers = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("robustness",
                                     "Perturb every link's scale orientation within +-D deg and "
                                     "rerun the frozen gait (paper Sec. 8.2)");
  cmd->add_option("project", o->project, "Project TOML file ([task] type = \"open_loop\")")
      ->required();
  cmd->add_option("--design", o->design,
                  "Design file {\"orientation_deg\": [...]} (default: the project's)");
  cmd->add_option("--perturb-deg", o->perturb_deg, "Half-width of the uniform error per link, deg")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--trials", o->trials, "Perturbed designs")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  cmd->add_option("--workers", o->workers,
                  "Simulation threads (0 = cores; results do not depend on it)");
  cmd->add_option("--out", o->out, "Output directory")->transform(output_path())->required();
  cmd->add_option("--scales", o->scales_dir, "Scale library directory");
  add_engine_option(cmd, o->engine);
  cmd->callback([o] {
    const ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(o->scales_dir));
    Project p = read_project(o->project, scales);
    apply_engine_option(o->engine, p);
    const std::vector<double> design =
        o->design.empty() ? p.design.orientation : read_design_file(o->design, p);
    RobustnessOptions r;
    r.perturb = deg_to_rad(o->perturb_deg);
    r.trials = o->trials;
    r.seed = o->seed;
    r.workers = o->workers > 0 ? o->workers : default_workers();
    fmt::print(stderr, "robustness {}: {} trials within +-{} deg on {} worker{}\n", o->project,
               r.trials, o->perturb_deg, r.workers, r.workers == 1 ? "" : "s");
    const RobustnessResult result = evaluate_robustness(p, scales, design, r);
    const fs::path out(o->out);
    write_file_atomic(out / "robustness.json", robustness_json(p, result, r).dump(2) + "\n");
    write_file_atomic(out / "trials.csv", robustness_trials_csv(p, result));
    std::vector<double> rotation;
    for (const RobustnessTrial& t : result.trials)
      rotation.push_back(t.diverged ? NAN : t.rotation_deg);
    gui::OffscreenRenderer renderer(1000, 650);
    gui::write_png(
        renderer.render(scene::histogram_scene(
            rotation, 20,
            {{"nominal", result.nominal.rotation_deg}, {"mean", result.mean_rotation_deg}},
            "rotation in simulation.duration (deg)",
            fmt::format("{}: {} designs within +-{:g} deg", p.name, r.trials, o->perturb_deg))),
        out / "histogram.png");
    fmt::print(
        "nominal rotation {:.1f} deg; perturbed: mean {:.1f}, min {:.1f}, max {:.1f}, std {:.1f} "
        "deg "
        "({:.0f}% of nominal){}\n",
        result.nominal.rotation_deg, result.mean_rotation_deg, result.min_rotation_deg,
        result.max_rotation_deg, result.std_rotation_deg,
        result.nominal.rotation_deg > 0
            ? 100.0 * result.mean_rotation_deg / result.nominal.rotation_deg
            : 0.0,
        result.diverged ? fmt::format("; {} trials diverged", result.diverged) : "");
    fmt::print("wrote {}/robustness.json, trials.csv, histogram.png\n", o->out);
  });
}

}  // namespace squama::app
