// `squama codesign PROJECT [--method M] [--designs N] --out DIR [--resume]`:
// trust-region co-design of scale orientations and a warm-started PPO
// controller on a point-navigation project (paper Alg. 2).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/engine_option.h"
#include "app/job_processes.h"
#include "engine/design/codesign.h"
#include "engine/design/codesign_problem.h"
#include "engine/design/free_links.h"
#include "engine/io/data_dir.h"
#include "engine/parsing/project_writer.h"
#include "engine/io/run_manifest.h"
#include "engine/learn/rollout.h"
#include "engine/model/codesign_method.h"
#include "engine/problem/navigation_problem.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"

namespace squama::app {

void add_codesign_command(CLI::App& app) {
  struct Options {
    std::string project, design, out, scales_dir, method, engine;
    std::optional<int> designs, iterations, eval_episodes, workers;
    int warmup = 0;
    std::optional<std::uint64_t> seed;
    bool resume = false, random_start = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "codesign", "Co-design scale orientations and a warm-started PPO controller (point navigation, paper Alg. 2)");
  cmd->add_option("project", o->project, "Project TOML file ([task] type = \"point_navigation\" or \"delivery\")")->required();
  CLI::Option* design = cmd->add_option("--design", o->design,
                                        "Start design {\"orientation_deg\": [...]} (default: the project's)");
  cmd->add_flag("--random-start", o->random_start,
                "Start from a design drawn uniformly from the seed (free links; with --method fixed_rl over N seeds: "
                "the best of N random designs)")
      ->excludes(design);
  std::string method_help = "Co-design method (default: [optimizer] method):";
  for (const CodesignMethodInfo& m : codesign_methods()) method_help += fmt::format("\n  {}: {}", m.name, m.help);
  cmd->add_option("--method", o->method, method_help);
  cmd->add_option("--designs", o->designs, "Design rounds, the start design first (default 40)");
  cmd->add_option("--ppo-iterations", o->iterations,
                  "PPO iterations (2048 control steps each) per design (default: [optimizer] ppo_iterations_per_design)");
  cmd->add_option("--warmup-iterations", o->warmup, "Extra PPO iterations on the start design before the search")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--eval-episodes", o->eval_episodes, "Episodes scoring each design (default: [optimizer] eval_episodes)");
  cmd->add_option("--seed", o->seed, "Random seed (default: [optimizer] seed)");
  cmd->add_option("--workers", o->workers, "Rollout threads (default: [optimizer] workers, 0 = cores)");
  cmd->add_option("--out", o->out, "Output directory")
      ->transform(output_path())->required();
  cmd->add_flag("--resume", o->resume, "Continue from OUT/checkpoint.json (same options)");
  cmd->add_option("--scales", o->scales_dir, "Scale library directory");
  add_engine_option(cmd, o->engine);
  cmd->callback([o] {
    const auto t0 = std::chrono::steady_clock::now();
    ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(o->scales_dir));
    NavigationProblem nav = load_navigation_problem(o->project, o->design, scales, engine_option(o->engine));
    if (o->random_start)
      nav.project.design.orientation = random_design(nav.project, o->seed.value_or(nav.project.optimizer.seed));
    const Project& p = nav.project;
    CodesignOptions c;
    c.method = o->method.empty() ? p.optimizer.method : o->method;
    c.designs = o->designs.value_or(40);
    c.ppo_iterations_per_design = o->iterations.value_or(p.optimizer.ppo_iterations_per_design);
    c.eval_episodes = o->eval_episodes.value_or(p.optimizer.eval_episodes);
    c.warmup_iterations = o->warmup;
    const int w = o->workers.value_or(p.optimizer.workers);
    c.workers = w > 0 ? w : default_workers();
    c.ppo.seed = o->seed.value_or(p.optimizer.seed);
    c.settings = p.optimizer;
    c.out_dir = o->out;
    c.resume = o->resume;
    c.action = nav.action_scaling();
    c.proposer.command = p.optimizer.external_command;
    c.proposer.timeout_s = p.optimizer.external_timeout;
    c.proposer.problem = codesign_problem_json(p, scales);
    c.observation_layout = nav.observation_layout();
    c.group = job_processes();
    const bool writer = rank_of(c.group) == 0;  // the other ranks print nothing
    if (writer) c.progress = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
    if (writer)
      fmt::print(
          stderr,
          "codesign {}: {}, {} designs x {} PPO iterations + {} warm-up ({} control steps) on {} "
          "worker{}\n",
          o->project, c.method, c.designs, c.ppo_iterations_per_design, c.warmup_iterations,
          (static_cast<long long>(c.designs) * c.ppo_iterations_per_design + c.warmup_iterations) *
              c.ppo.batch(),
          c.workers, c.workers == 1 ? "" : "s");
    const DesignRunResult r =
        run_codesign(p, [&nav](const std::vector<double>& d) { return nav.make_env(d); }, c);

    const DesignRecord& start = r.history.front();
    const DesignRecord& best = r.history[static_cast<size_t>(r.best)];
    Project best_project = p;
    best_project.design.orientation = best.orientation;
    if (writer) write_project(best_project, o->out + "/project.toml");
    RunManifest manifest{"codesign", c.method, o->project, c.ppo.seed, c.workers, r.history.back().control_steps,
                         r.history.back().eval_control_steps, r.finished};
    manifest.extra = {{"designs", static_cast<int>(r.history.size())},
                      {"ppo_iterations_per_design", c.ppo_iterations_per_design},
                      {"warmup_iterations", c.warmup_iterations}};
    manifest.extra["engine"] = name_of(sim_engine_names(), nav.model->engine());
    if (r.finished) {
      // The engine cross-check: the final policy on Simbody too (eval.json, run.json).
      std::unique_ptr<NavigationProblem> ref_problem = reference_problem(nav, scales);
      ReferenceEngine reference;
      if (ref_problem) {
        reference = {[&ref_problem](const std::vector<double>& d) { return ref_problem->make_env(d); },
                     name_of(sim_engine_names(), nav.model->engine()), "simbody"};
      }
      const FinalEvaluation final_eval = codesign_final_eval(
          [&nav](const std::vector<double>& d) { return nav.make_env(d); }, c, r, reference);
      const TaskSummary& e = final_eval.summary;
      if (final_eval.engine_check) manifest.extra["engine_check"] = final_eval.engine_check->json;
      if (writer)
        fmt::print("best design (round {}): {} deg; 16-episode eval: {}\n", best.round,
                 nlohmann::json(to_degrees(best.orientation)).dump(), nav_summary_line(e));
    }
    manifest.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    manifest.extra["processes"] = ranks_of(c.group);
    if (!writer) return;
    write_run_manifest(o->out, manifest);
    // The task's headline metrics (net speed for navigation, which names it).
    auto headline = [](const TaskSummary& s) {
      const double* net = s.find("net_speed_m_s");
      return net ? fmt::format("net speed {:.4f} m/s", *net) : metrics_text(s);
    };
    fmt::print("start design: eval return {:.3f}, {}; best (round {}): return {:.3f}, {}\n", start.score,
               headline(start.eval), best.round, r.history.back().best_score, headline(best.eval));
    fmt::print("wrote {}/design_history.csv, best_design.json, policy.json (best design's), final_policy.json, project.toml, run.json{}\n",
                o->out, r.finished ? ", eval.json" : " (stopped early: --resume continues)");
  });
}

}  // namespace squama::app
