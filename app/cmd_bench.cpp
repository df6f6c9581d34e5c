// `squama bench sim|rollout ...`: benchmarks that print JSON.
#include <fmt/format.h>

#include <cstdio>

#include "app/commands.h"
#include "engine/bench/rollout_bench.h"
#include "engine/bench/sim_bench.h"
#include "engine/io/data_dir.h"
#include "engine/model/enum_names.h"
#include "engine/util/user_error.h"

namespace squama::app {

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks (print JSON)");
  bench->require_subcommand(1);
  struct SimOptions {
    std::vector<int> links{3, 5, 8};
    std::string mode = "planar";
    double seconds = 10.0;
    int repeats = 3;
  };
  auto opt = std::make_shared<SimOptions>();
  CLI::App* sim = bench->add_subcommand("sim", "Simulation speed of the benchmark chain robot");
  sim->add_option("--links", opt->links, "Link counts")->capture_default_str();
  sim->add_option("--mode", opt->mode, "planar or contact")
      ->check(CLI::IsMember(names(sim_mode_names())))->capture_default_str();
  sim->add_option("--seconds", opt->seconds, "Simulated seconds per run")
      ->check(CLI::PositiveNumber)->capture_default_str();
  sim->add_option("--repeats", opt->repeats, "Runs per link count (median reported)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  sim->callback([opt] {
    ScaleLibrary scales = ScaleLibrary::load(default_scales_dir());
    nlohmann::json results = nlohmann::json::array();
    for (int n : opt->links) {
      if (n < 1) throw UserError("--links: each link count must be >= 1");
      SimMode mode = value_of(sim_mode_names(), opt->mode, SimMode::planar);
      results.push_back(bench_json(bench_sim(n, mode, opt->seconds, opt->repeats, scales)));
      fmt::print(stderr, "bench sim: {} links done\n", n);
    }
    fmt::print("{}\n", nlohmann::json{{"results", results}}.dump(2));
  });
  struct RolloutOptions {
    std::vector<int> workers{1, 2};
    int steps = 64;
    int repeats = 2;
    std::string project;
  };
  auto ro = std::make_shared<RolloutOptions>();
  CLI::App* rollout =
      bench->add_subcommand("rollout", "Rollout speed on projects/three_link_nav.toml (8 envs)");
  rollout->add_option("--workers", ro->workers, "Worker counts")->capture_default_str();
  rollout->add_option("--steps", ro->steps, "Control steps per environment per rollout")
      ->check(CLI::PositiveNumber)->capture_default_str();
  rollout->add_option("--repeats", ro->repeats, "Rollouts per worker count (best reported)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  rollout->add_option("--project", ro->project, "Project (default: projects/three_link_nav.toml)");
  rollout->callback([ro] {
    for (int w : ro->workers)
      if (w < 1) throw UserError("--workers: each worker count must be >= 1");
    ScaleLibrary scales = ScaleLibrary::load(default_scales_dir());
    std::string project =
        ro->project.empty() ? (data_dir() / "projects/three_link_nav.toml").string() : ro->project;
    auto results = bench_rollout(project, ro->workers, ro->steps, ro->repeats, scales);
    fmt::print("{}\n", rollout_bench_json(results).dump(2));
  });
}

}  // namespace squama::app
