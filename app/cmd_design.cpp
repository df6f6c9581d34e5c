// `squama design PROJECT [--method M] [--evaluations N] [--seed S] --out DIR [--resume]`:
// optimizes the scale orientations of an open-loop (frozen-control) project.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/engine_option.h"
#include "engine/design/design_comparison.h"
#include "engine/design/design_search.h"
#include "engine/design/design_table.h"
#include "engine/io/data_dir.h"
#include "engine/io/design_file.h"
#include "engine/parsing/project_reader.h"
#include "engine/parsing/project_writer.h"
#include "engine/io/run_manifest.h"
#include "engine/learn/rollout.h"
#include "engine/sim/simulator.h"
#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama::app {

namespace {

struct Options {
  std::string project, design, out, scales_dir, method, engine;
  std::vector<std::string> compare;
  int evaluations = 100, batch = 2, workers = 0, seeds = 3;
  std::optional<std::uint64_t> seed;
  bool resume = false;
};

struct Setup {
  Project project;
  ObjectiveFactory objective;
  DesignSearchOptions search;
  int workers = 1;
};

// One search into `dir`, and its best design as a runnable folder (project.toml
// with the design applied, trajectory.csv, summary.json, run.json).
DesignRunResult search_into(const Setup& setup, const ScaleLibrary& scales, const std::string& method,
                               std::uint64_t seed, const std::string& dir, const Options& o, const std::string& prefix) {
  const auto t0 = std::chrono::steady_clock::now();
  const Project& p = setup.project;
  DesignSearchOptions s = setup.search;
  s.method = method;
  s.seed = seed;
  s.batch = method == "nlopt" ? 1 : o.batch;
  s.out_dir = dir;
  s.progress = [prefix](const std::string& line) { fmt::print(stderr, "{}{}\n", prefix, line); };
  fmt::print(stderr,
             "{}design {}: {}, seed {}, {} evaluations ({}, {:.0f} s of gait each) in rounds of {} "
             "on {} worker{}\n",
             prefix, o.project, method, static_cast<unsigned long long>(seed), s.evaluations,
             s.score_name, p.sim.duration, s.batch, setup.workers, setup.workers == 1 ? "" : "s");
  const DesignRunResult r = run_design_search(p, setup.objective, s);

  const DesignRecord& best = r.history[static_cast<size_t>(r.best)];
  Project best_project = p;
  best_project.design.orientation = best.orientation;
  SimModel model(best_project, scales);
  Simulator sim(model);
  const OpenLoopRun run = run_open_loop(sim, p.sim.duration, 0.05);
  write_file_atomic(dir + "/trajectory.csv", trajectory_csv(best_project, run.samples));
  nlohmann::json summary = summary_json(run.summary);
  summary["project"] = o.project;
  write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  write_project(best_project, dir + "/project.toml");
  RunManifest manifest{"design", method, o.project, seed, setup.workers, r.history.back().control_steps};
  manifest.finished = r.finished;
  manifest.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  manifest.extra = {{"objective", s.score_name},
                    {"evaluations", static_cast<int>(r.history.size())},
                    {"batch", s.batch},
                    {"best_heading_change_deg", rad_to_deg(run.summary.heading_change)},
                    {"best_forward_distance_m", run.summary.forward_distance}};
  write_run_manifest(dir, manifest);
  fmt::print(stderr, "{}best design in {:.0f} s: forward {:.3f} m, heading change {:.1f} deg\n", prefix,
               p.sim.duration, run.summary.forward_distance, rad_to_deg(run.summary.heading_change));
  return r;
}

void compare(const Setup& setup, const ScaleLibrary& scales, const Options& o) {
  std::vector<ComparisonRun> runs;
  const std::uint64_t first = o.seed.value_or(setup.project.optimizer.seed);
  std::vector<std::string> methods = o.compare;
  std::erase(methods, std::string());  // "a,,b" and a trailing comma
  if (methods.empty()) throw UserError("--compare: give a comma-separated list of methods (e.g. trust_region,bo,random,nlopt)");
  for (const std::string& m : methods)
    for (int k = 0; k < o.seeds; ++k) {
      const std::uint64_t seed = first + static_cast<std::uint64_t>(k);
      const std::string dir = fmt::format("{}/{}/seed{}", o.out, m, seed);
      runs.push_back({m, seed, search_into(setup, scales, m, seed, dir, o, fmt::format("[{} seed {}] ", m, seed))});
    }
  write_file_atomic(o.out + "/comparison.csv", comparison_csv(runs));
  const std::string table = comparison_markdown(runs, setup.search.score_name);
  write_file_atomic(o.out + "/comparison.md", table);
  write_file_atomic(o.out + "/best_so_far.csv", best_so_far_csv(runs));
  fmt::print("{}", table);
  fmt::print("wrote {}/comparison.md, comparison.csv, best_so_far.csv and one run folder per method and seed\n",
              o.out);
}

}  // namespace

void add_design_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "design", "Optimize the scale orientations of an open-loop project (frozen control): trust-region BO and baselines");
  cmd->add_option("project", o->project, "Project TOML file ([task] type = \"open_loop\")")->required();
  cmd->add_option("--design", o->design, "Start design {\"orientation_deg\": [...]} (default: the project's)");
  cmd->add_option("--method", o->method,
                  "trust_region (TuRBO, periodic GP, Thompson sampling), bo (global GP-EI), random, nlopt "
                  "(derivative-free, [optimizer] nlopt_algorithm); default: [optimizer] method");
  cmd->add_option("--compare", o->compare,
                  "Comma-separated methods to run on the same budget over --seeds seeds each: "
                  "OUT/comparison.md, comparison.csv, best_so_far.csv, OUT/<method>/seed<k>/")
      ->delimiter(',');
  cmd->add_option("--seeds", o->seeds, "With --compare: seeds per method (--seed, --seed + 1, ...)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--evaluations", o->evaluations, "Designs to simulate per search, the project's own first")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--batch", o->batch, "Designs per round, simulated in parallel (results depend on it, not on --workers)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--seed", o->seed, "Random seed (default: [optimizer] seed)");
  cmd->add_option("--workers", o->workers, "Simulation threads (default: [optimizer] workers, 0 = cores)");
  cmd->add_option("--out", o->out, "Output directory")
      ->transform(output_path())->required();
  cmd->add_flag("--resume", o->resume, "Continue from OUT/checkpoint.json (same method, seed and batch)");
  cmd->add_option("--scales", o->scales_dir, "Scale library directory");
  add_engine_option(cmd, o->engine);
  cmd->callback([o] {
    ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(o->scales_dir));
    Setup setup;
    setup.project = read_project(o->project, scales);
    Project& p = setup.project;
    if (!o->design.empty()) apply_design_file(o->design, p);
    apply_engine_option(o->engine, p);
    setup.objective = open_loop_objective(p, scales);
    setup.workers = o->workers > 0 ? o->workers : p.optimizer.workers > 0 ? p.optimizer.workers : default_workers();
    DesignSearchOptions& s = setup.search;
    s.evaluations = o->evaluations;
    s.workers = setup.workers;
    s.settings = p.optimizer;
    s.resume = o->resume;
    s.score_name = objective_label(p);
    s.control_steps_per_evaluation = control_steps_per_evaluation(p);
    if (!o->compare.empty()) {
      if (!o->method.empty()) throw UserError("--method and --compare: give one of them");
      compare(setup, scales, *o);
      return;
    }
    const std::string method = o->method.empty() ? p.optimizer.method : o->method;
    const DesignRunResult r = search_into(setup, scales, method, o->seed.value_or(p.optimizer.seed), o->out, *o, "");
    const DesignRecord& start = r.history.front();
    const DesignRecord& best = r.history[static_cast<size_t>(r.best)];
    fmt::print("{:<22} {:<34} {}\n", "", "orientation (deg)", s.score_name);
    fmt::print("{:<22} {:<34} {:.6g}\n", "project's design", degrees_text(start.orientation, 1), start.score);
    fmt::print("{:<22} {:<34} {:.6g}\n", fmt::format("best (evaluation {})", best.evaluation),
                degrees_text(best.orientation, 1), best.score);
    fmt::print("wrote {}/design_history.csv, best_design.json, project.toml, trajectory.csv, summary.json, run.json{}\n",
                o->out, r.finished ? "" : " (stopped early: --resume continues)");
  });
}

}  // namespace squama::app
