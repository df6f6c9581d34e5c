// `squama train PROJECT [--design FILE] --steps N --seed S --out DIR [--resume] [--workers N]`
#include <chrono>
#include <fmt/format.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/engine_option.h"
#include "app/job_processes.h"
#include "engine/io/data_dir.h"
#include "engine/parsing/project_writer.h"
#include "engine/io/run_manifest.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/learn/train_run.h"
#include "engine/learn/rollout.h"
#include "engine/problem/navigation_problem.h"

namespace squama::app {

void add_train_command(CLI::App& app) {
  struct Options {
    std::string project, design, out, scales_dir, engine;
    long long steps = 0;
    std::uint64_t seed = 1;
    int workers = 0, eval_episodes = 16;
    bool resume = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("train", "Train a PPO point-navigation policy on a fixed design");
  cmd->add_option("project", opt->project, "Project TOML file ([task] type = \"point_navigation\" or \"delivery\")")
      ->required();
  cmd->add_option("--design", opt->design,
                  "Design JSON {\"orientation_deg\": [...]} (default: the project's)");
  cmd->add_option("--steps", opt->steps, "Control steps to train (multiple of 2048)")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", opt->seed, "Random seed")->capture_default_str();
  cmd->add_option("--out", opt->out, "Output directory")
      ->transform(output_path())->required();
  cmd->add_option("--workers", opt->workers, "Rollout threads (default: number of cores)");
  cmd->add_option("--eval-episodes", opt->eval_episodes, "Episodes for eval.json")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", opt->resume, "Continue from OUT/checkpoint.json");
  cmd->add_option("--scales", opt->scales_dir, "Scale library directory");
  add_engine_option(cmd, opt->engine);
  cmd->callback([opt] {
    ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(opt->scales_dir));
    NavigationProblem p = load_navigation_problem(opt->project, opt->design, scales, engine_option(opt->engine));
    PpoConfig cfg;
    cfg.seed = opt->seed;
    cfg.total_steps = opt->steps;
    if (cfg.iterations() < 1)
      throw UserError("--steps: must be at least one batch (2048 control steps)");
    TrainRunOptions o;
    o.out_dir = opt->out;
    o.resume = opt->resume;
    o.workers = opt->workers > 0 ? opt->workers : default_workers();
    o.eval_episodes = opt->eval_episodes;
    o.eval_seed = opt->seed + 1'000'003;
    o.action = p.action_scaling();
    o.observation_layout = p.observation_layout();
    o.eval_extra = {{"project", opt->project}, {"train_seed", opt->seed}};
    o.progress = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
    o.group = job_processes();
    // The engine cross-check: a policy trained on the planar kernel is
    // evaluated on Simbody too (eval.json and run.json: engine_check).
    o.engine = name_of(sim_engine_names(), p.model->engine());
    std::unique_ptr<NavigationProblem> reference = reference_problem(p, scales);
    if (reference) {
      o.reference_engine = "simbody";
      o.make_reference_env = [&reference] { return reference->make_env(); };
    }
    const bool writer = rank_of(o.group) == 0;
    if (writer)
      fmt::print(stderr, "training {}: {} iterations of {} control steps on {} process(es) x {} workers\n",
                 opt->project, cfg.iterations(), cfg.batch(), ranks_of(o.group), o.workers);
    // The project as trained (design applied): `squama render DIR`, `squama gui DIR`;
    // and the run manifest, completed when the run finishes.
    if (writer) write_project(p.project, opt->out + "/project.toml");
    const auto t0 = std::chrono::steady_clock::now();
    RunManifest manifest{"train", "ppo", opt->project, opt->seed, o.workers, cfg.total_steps};
    manifest.extra = {{"orientation_deg", to_degrees(p.project.design.orientation)},
                      {"resumed", opt->resume},
                      {"processes", ranks_of(o.group)}};
    if (writer) write_run_manifest(opt->out, manifest);
    TrainRunResult r = train_run(
        cfg, [&p] { return p.make_env(); }, o);
    manifest.finished = r.finished;
    manifest.eval_control_steps = r.eval.control_steps;
    manifest.extra["engine"] = o.engine;
    if (r.engine_check) manifest.extra["engine_check"] = r.engine_check->json;
    manifest.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!writer) return;
    write_run_manifest(opt->out, manifest);
    fmt::print("eval: {}\n", nav_summary_line(r.eval.summary));
    fmt::print("wrote {}/policy.json, curves.csv, eval.json, checkpoint.json, project.toml, run.json\n", opt->out);
  });
}

}  // namespace squama::app
