// `squama eval PROJECT (--policy FILE | --baseline zero|random) [--design FILE] --episodes K --seed
// S --out DIR`
#include <fmt/format.h>

#include <cstdio>

#include "app/commands.h"
#include "app/engine_option.h"
#include "engine/io/data_dir.h"
#include "engine/learn/evaluate.h"
#include "engine/problem/navigation_problem.h"
#include "engine/util/atomic_file.h"

namespace squama::app {

void add_eval_command(CLI::App& app) {
  struct Options {
    std::string project, design, policy, baseline, out, scales_dir, engine;
    int episodes = 16;
    std::uint64_t seed = 1;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Evaluate a point-navigation policy; write eval.json and trajectory.csv");
  cmd->add_option("project", opt->project, "Project TOML file")->required();
  auto* pol = cmd->add_option("--policy", opt->policy, "policy.json from squama train");
  auto* base =
      cmd->add_option("--baseline", opt->baseline, "A reference policy instead: zero or random")
          ->check(CLI::IsMember({"zero", "random"}));
  pol->excludes(base);
  cmd->add_option("--design", opt->design, "Design JSON (default: the project's)");
  cmd->add_option("--episodes", opt->episodes, "Episodes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", opt->seed, "Seed of the targets")->capture_default_str();
  cmd->add_option("--out", opt->out, "Output directory")
      ->transform(output_path())->required();
  cmd->add_option("--scales", opt->scales_dir, "Scale library directory");
  add_engine_option(cmd, opt->engine);
  cmd->callback([opt] {
    if (opt->policy.empty() && opt->baseline.empty())
      throw UserError("eval: give --policy FILE or --baseline");
    ScaleLibrary scales = ScaleLibrary::load(scales_dir_or_default(opt->scales_dir));
    NavigationProblem p = load_navigation_problem(opt->project, opt->design, scales, engine_option(opt->engine));
    std::unique_ptr<Environment> env = p.make_env();
    ActionRule rule;
    if (!opt->policy.empty()) {
      rule = navigation_policy_rule(load_policy(opt->policy), p.project, opt->policy);
    } else {
      rule =
          opt->baseline == "zero" ? zero_actions() : random_actions(env->action_size(), opt->seed);
    }
    NavTrajectory traj = nav_trajectory_header(p.project);
    Evaluation e =
        evaluate(*env, rule, opt->episodes, opt->seed, [&](int k, int t, const Environment& en) {
          traj.record(k, t, en);
        });
    nlohmann::json j = task_summary_json(e.summary);
    j["policy"] = opt->policy.empty() ? opt->baseline : opt->policy;
    j["project"] = opt->project;
    j["seed"] = opt->seed;
    write_file_atomic(opt->out + "/eval.json", j.dump(2) + "\n");
    write_file_atomic(opt->out + "/trajectory.csv", traj.csv);
    fmt::print("{}\n", nav_summary_line(e.summary));
  });
}

}  // namespace squama::app
