// `squama design PROJECT [--method M] [--evaluations N] [--seed S] --out DIR [--resume]`:
// optimizes the scale orientations of an open-loop (frozen-control) project.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "engine/design/design_search.h"
#include "engine/io/data_dir.h"
#include "engine/io/design_file.h"
#include "engine/io/project_reader.h"
#include "engine/io/project_writer.h"
#include "engine/rollout/rollout.h"
#include "engine/sim/simulator.h"
#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama::app {

namespace {

std::string degrees(const std::vector<double>& rad) {
  std::string s;
  for (double d : rad) s += fmt::format("{}{:.1f}", s.empty() ? "" : ", ", d * 180.0 / kPi);
  return s;
}

}  // namespace

void add_design_command(CLI::App& app) {
  struct Options {
    std::string project, design, out, scales_dir, method;
    int evaluations = 100, batch = 2, workers = 0;
    std::optional<std::uint64_t> seed;
    bool resume = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "design", "Optimize the scale orientations of an open-loop project (frozen control): trust-region BO and baselines");
  cmd->add_option("project", o->project, "Project TOML file ([task] type = \"open_loop\")")->required();
  cmd->add_option("--design", o->design, "Start design {\"orientation_deg\": [...]} (default: the project's)");
  cmd->add_option("--method", o->method,
                  "trust_region (TuRBO, periodic GP, Thompson sampling), bo (global GP-EI), random, nlopt "
                  "(derivative-free, [optimizer] nlopt_algorithm); default: [optimizer] method");
  cmd->add_option("--evaluations", o->evaluations, "Designs to simulate, the project's own first")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--batch", o->batch, "Designs per round, simulated in parallel (results depend on it, not on --workers)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--seed", o->seed, "Random seed (default: [optimizer] seed)");
  cmd->add_option("--workers", o->workers, "Simulation threads (default: [optimizer] workers, 0 = cores)");
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->add_flag("--resume", o->resume, "Continue from OUT/checkpoint.json (same method, seed and batch)");
  cmd->add_option("--scales", o->scales_dir, "Scale library directory");
  cmd->callback([o] {
    const auto t0 = std::chrono::steady_clock::now();
    ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(o->scales_dir));
    Project p = read_project(o->project, scales);
    if (!o->design.empty()) apply_design_file(o->design, p);
    ObjectiveFactory objective = open_loop_objective(p, scales);
    DesignSearchOptions s;
    s.method = o->method.empty() ? p.optimizer.method : o->method;
    s.evaluations = o->evaluations;
    s.batch = s.method == "nlopt" ? 1 : o->batch;
    const int workers = o->workers > 0 ? o->workers : p.optimizer.workers > 0 ? p.optimizer.workers : default_workers();
    s.workers = workers;
    s.seed = o->seed.value_or(p.optimizer.seed);
    s.settings = p.optimizer;
    s.out_dir = o->out;
    s.resume = o->resume;
    s.score_name = objective_label(p);
    s.control_steps_per_evaluation = control_steps_per_evaluation(p);
    s.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    std::fprintf(stderr, "design %s: %s, %d evaluations (%s, %.0f s of gait each) in rounds of %d on %d workers\n",
                 o->project.c_str(), s.method.c_str(), s.evaluations, s.score_name.c_str(), p.sim.duration, s.batch,
                 workers);
    const DesignSearchResult r = run_design_search(p, objective, s);

    // The best design as a runnable project, with its trajectory.
    const DesignRecord& start = r.history.front();
    const DesignRecord& best = r.history[static_cast<size_t>(r.best)];
    Project best_project = p;
    best_project.design.orientation = best.orientation;
    SimModel model(best_project, scales);
    Simulator sim(model);
    const OpenLoopRun run = run_open_loop(sim, p.sim.duration, 0.05);
    write_file_atomic(o->out + "/trajectory.csv", trajectory_csv(best_project, run.samples));
    nlohmann::json summary = summary_json(run.summary);
    summary["project"] = o->project;
    write_file_atomic(o->out + "/summary.json", summary.dump(2) + "\n");
    write_project(best_project, o->out + "/project.toml");
    nlohmann::json manifest = {{"command", "design"},
                               {"method", s.method},
                               {"squama_version", SQUAMA_VERSION},
                               {"project", o->project},
                               {"objective", s.score_name},
                               {"seed", s.seed},
                               {"evaluations", static_cast<int>(r.history.size())},
                               {"batch", s.batch},
                               {"workers", workers},
                               {"control_steps", r.history.back().control_steps},
                               {"finished", r.finished},
                               {"wall_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    write_file_atomic(o->out + "/run.json", manifest.dump(2) + "\n");

    std::printf("%-22s %-34s %s\n", "", "orientation (deg)", s.score_name.c_str());
    std::printf("%-22s %-34s %.6g\n", "project's design", degrees(start.orientation).c_str(), start.score);
    std::printf("%-22s %-34s %.6g\n", fmt::format("best (evaluation {})", best.evaluation).c_str(),
                degrees(best.orientation).c_str(), best.score);
    std::printf("best design in %.0f s: forward %.3f m, heading change %.1f deg\n", p.sim.duration,
                run.summary.forward_distance, run.summary.heading_change * 180.0 / kPi);
    std::printf("wrote %s/design_history.csv, best_design.json, project.toml, trajectory.csv, summary.json, run.json%s\n",
                o->out.c_str(), r.finished ? "" : " (stopped early: --resume continues)");
  });
}

}  // namespace squama::app
