// `squama simulate PROJECT [--design FILE] [--seconds T] --out DIR`
#include <fmt/format.h>

#include <cstdio>

#include "app/commands.h"
#include "app/engine_option.h"
#include "engine/parsing/project_writer.h"
#include "engine/io/data_dir.h"
#include "engine/io/design_file.h"
#include "engine/parsing/project_reader.h"
#include "engine/design/design_objective.h"
#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"

namespace squama::app {

void add_simulate_command(CLI::App& app) {
  struct Options {
    std::string project, design, out, scales_dir, engine;
    double seconds = 0.0;
    double sample_rate = 100.0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("simulate", "Simulate a project's open-loop gait; write trajectory.csv and summary.json");
  cmd->add_option("project", opt->project, "Project TOML file")->required();
  cmd->add_option("--design", opt->design, "Design JSON {\"orientation_deg\": [...]} (default: the project's)");
  cmd->add_option("--seconds", opt->seconds, "Simulated time [s] (default: simulation.duration)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--sample-rate", opt->sample_rate, "Trajectory rows per simulated second")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--out", opt->out, "Output directory")
      ->transform(output_path())->required();
  cmd->add_option("--scales", opt->scales_dir, "Scale library directory");
  add_engine_option(cmd, opt->engine);
  cmd->callback([opt] {
    ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(opt->scales_dir));
    Project p = read_project(opt->project, scales);
    if (!opt->design.empty()) apply_design_file(opt->design, p);
    apply_engine_option(opt->engine, p);
    double seconds = opt->seconds > 0 ? opt->seconds : p.sim.duration;
    SimModel model(p, scales);
    Simulator sim(model);
    fmt::print(stderr, "simulating {}: {:.2f} s at {:.3g} s steps on {}...\n", opt->project, seconds,
               p.sim.time_step, name_of(sim_engine_names(), model.engine()));
    OpenLoopRun run = run_open_loop(sim, seconds, 1.0 / opt->sample_rate);
    std::string dir = opt->out;
    write_file_atomic(dir + "/trajectory.csv", trajectory_csv(p, run.samples));
    nlohmann::json summary = summary_json(run.summary);
    summary["project"] = opt->project;
    summary["engine"] = name_of(sim_engine_names(), model.engine());
    summary["orientation_deg"] = to_degrees(p.design.orientation);
    summary["orientation_rad"] = p.design.orientation;
    if (p.task.type == TaskType::open_loop)  // what `squama design` scores this design
      summary["objective"] = {{"name", objective_label(p)}, {"score", objective_score(p, run.summary)}};
    write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
    write_project(p, dir + "/project.toml");  // the project as run (design applied): `squama render DIR`
    const RunSummary& r = run.summary;
    fmt::print("com displacement {:.4f} m, forward {:.4f} m, path {:.4f} m, heading change {:.1f} deg, "
                "{} steps in {:.2f} s wall ({:.1f} us/step)\n",
                r.com_displacement, r.forward_distance, r.com_path_length, r.heading_change * 57.29577951308232,
                r.sim_steps, r.wall_seconds, 1e6 * r.wall_seconds / std::max(1L, r.sim_steps));
    fmt::print("wrote {}/trajectory.csv, summary.json and project.toml\n", dir);
  });
}

}  // namespace squama::app
