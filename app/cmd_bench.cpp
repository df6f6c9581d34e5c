// `squama bench sim|rollout ...`: benchmarks that print JSON.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "app/commands.h"
#include "engine/bench/accuracy_bench.h"
#include "engine/bench/rollout_bench.h"
#include "engine/bench/sim_bench.h"
#include "engine/bench/train_bench.h"
#include "engine/io/data_dir.h"
#include "engine/model/enum_names.h"
#include "engine/parsing/project_reader.h"
#include "engine/util/user_error.h"

namespace squama::app {

namespace {

// --engine as given, or by default the planar kernel and Simbody side by side
// where the kernel can step the model (planar mode, implicit_euler), else Simbody.
std::vector<SimEngine> bench_engines(const std::vector<std::string>& given, bool kernel_can) {
  std::vector<SimEngine> out;
  for (const std::string& e : given) out.push_back(value_of(sim_engine_names(), e, SimEngine::simbody));
  if (out.empty()) out = kernel_can ? std::vector{SimEngine::planar_kernel, SimEngine::simbody} : std::vector{SimEngine::simbody};
  if (!kernel_can && std::count(out.begin(), out.end(), SimEngine::planar_kernel))
    throw UserError("--engine planar_kernel: the planar kernel steps planar mode with implicit_euler only");
  return out;
}

bool kernel_can_step(const std::string& project_file, const ScaleLibrary& scales) {
  const Project p = read_project(project_file, scales);
  return p.sim.mode == SimMode::planar && p.sim.integrator == Integrator::implicit_euler;
}

void add_engines_option(CLI::App* cmd, std::vector<std::string>& engines) {
  cmd->add_option("--engine", engines,
                  "Engines to run side by side (default: planar_kernel and simbody where the kernel can step the "
                  "model, else simbody)")
      ->check(CLI::IsMember({"planar_kernel", "simbody"}));
}

}  // namespace

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks (print JSON)");
  bench->require_subcommand(1);
  struct SimOptions {
    std::vector<int> links{3, 5, 8};
    std::string mode = "planar";
    double seconds = 10.0;
    int repeats = 3;
    std::string integrator = "implicit_euler";
    double time_step = 0.001;
    std::vector<std::string> engines;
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
  sim->add_option("--integrator", opt->integrator, "implicit_euler or rosenbrock2")
      ->check(CLI::IsMember(names(integrator_names())))->capture_default_str();
  sim->add_option("--time-step", opt->time_step, "Integrator step [s]")
      ->check(CLI::Range(1e-5, 0.01))->capture_default_str();
  add_engines_option(sim, opt->engines);
  sim->callback([opt] {
    ScaleLibrary scales = ScaleLibrary::load(default_scales_dir());
    const SimMode mode = value_of(sim_mode_names(), opt->mode, SimMode::planar);
    const Integrator integrator = value_of(integrator_names(), opt->integrator, Integrator::implicit_euler);
    const std::vector<SimEngine> engines =
        bench_engines(opt->engines, mode == SimMode::planar && integrator == Integrator::implicit_euler);
    nlohmann::json results = nlohmann::json::array(), speedups = nlohmann::json::array();
    for (int n : opt->links) {
      if (n < 1) throw UserError("--links: each link count must be >= 1");
      std::vector<SimBenchResult> row;
      for (SimEngine engine : engines) {
        row.push_back(bench_sim(n, mode, opt->seconds, opt->repeats, scales, {integrator, opt->time_step, engine}));
        results.push_back(bench_json(row.back()));
      }
      auto of = [&](SimEngine e) {
        return std::find_if(row.begin(), row.end(), [&](const SimBenchResult& r) { return r.engine == e; });
      };
      if (of(SimEngine::planar_kernel) != row.end() && of(SimEngine::simbody) != row.end())
        speedups.push_back({{"links", n},
                            {"kernel_speedup", of(SimEngine::simbody)->us_per_sim_ms /
                                                   of(SimEngine::planar_kernel)->us_per_sim_ms}});
      fmt::print(stderr, "bench sim: {} links done\n", n);
    }
    nlohmann::json out{{"results", results}};
    if (!speedups.empty()) out["speedup"] = speedups;
    fmt::print("{}\n", out.dump(2));
  });
  struct RolloutOptions {
    std::vector<int> workers{1, 2};
    int steps = 64;
    int repeats = 2;
    std::string project;
    std::vector<std::string> engines;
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
  add_engines_option(rollout, ro->engines);
  rollout->callback([ro] {
    for (int w : ro->workers)
      if (w < 1) throw UserError("--workers: each worker count must be >= 1");
    ScaleLibrary scales = ScaleLibrary::load(default_scales_dir());
    std::string project =
        ro->project.empty() ? (data_dir() / "projects/three_link_nav.toml").string() : ro->project;
    std::vector<RolloutBenchResult> results;
    for (SimEngine e : bench_engines(ro->engines, kernel_can_step(project, scales)))
      for (const RolloutBenchResult& r : bench_rollout(project, ro->workers, ro->steps, ro->repeats, scales, e))
        results.push_back(r);
    fmt::print("{}\n", rollout_bench_json(results).dump(2));
  });
  struct TrainOptions {
    std::vector<int> workers{1, 2};
    int iterations = 3;
    std::string project;
    std::vector<std::string> engines;
  };
  auto to = std::make_shared<TrainOptions>();
  CLI::App* train = bench->add_subcommand(
      "train", "Training speed: full PPO iterations (rollout + update) on projects/three_link_nav.toml");
  train->add_option("--workers", to->workers, "Worker counts")->capture_default_str();
  train->add_option("--iterations", to->iterations, "PPO iterations of 2048 control steps per worker count")
      ->check(CLI::PositiveNumber)->capture_default_str();
  train->add_option("--project", to->project, "Project (default: projects/three_link_nav.toml)");
  add_engines_option(train, to->engines);
  train->callback([to] {
    for (int w : to->workers)
      if (w < 1) throw UserError("--workers: each worker count must be >= 1");
    ScaleLibrary scales = ScaleLibrary::load(default_scales_dir());
    std::string project =
        to->project.empty() ? (data_dir() / "projects/three_link_nav.toml").string() : to->project;
    std::vector<TrainBenchResult> results;
    for (SimEngine e : bench_engines(to->engines, kernel_can_step(project, scales))) {
      for (const TrainBenchResult& r : bench_train(project, to->workers, to->iterations, scales, e))
        results.push_back(r);
      fmt::print(stderr, "bench train: {} done\n", name_of(sim_engine_names(), e));
    }
    fmt::print("{}\n", train_bench_json(results).dump(2));
  });
  struct AccuracyOptions {
    std::vector<std::string> integrators{"implicit_euler", "rosenbrock2"};
    std::vector<double> steps{0.001, 0.002, 0.004, 0.005};
    std::vector<std::string> cases;
    std::vector<std::string> projects;
  };
  auto ao = std::make_shared<AccuracyOptions>();
  CLI::App* accuracy = bench->add_subcommand(
      "accuracy", "COM and heading error after 10 s against ROS2 at 1/16 ms, per case and scheme");
  accuracy->add_option("--integrators", ao->integrators, "Integrators")
      ->check(CLI::IsMember(names(integrator_names())))->capture_default_str();
  accuracy->add_option("--steps", ao->steps, "Time steps [s]")->capture_default_str();
  accuracy->add_option("--cases", ao->cases, "Cases (default: all)");
  accuracy->add_option("--project", ao->projects, "Also (or with --cases none: only) these projects' open-loop gaits");
  accuracy->callback([ao] {
    ScaleLibrary scales = ScaleLibrary::load(default_scales_dir());
    std::vector<Scheme> schemes;
    for (const std::string& name : ao->integrators)
      for (double h : ao->steps) {
        if (!(h > 0 && h <= 0.01)) throw UserError(fmt::format("--steps: {} is not within (0, 0.01] s", h));
        schemes.push_back({value_of(integrator_names(), name, Integrator::implicit_euler), h});
      }
    nlohmann::json results = nlohmann::json::array();
    std::vector<AccuracyCase> cases = accuracy_cases(scales);
    for (const std::string& file : ao->projects) {
      Project p = read_project(file, scales);
      cases.push_back({p.name, p});
      if (!ao->cases.empty()) ao->cases.push_back(p.name);
    }
    for (const AccuracyCase& c : cases) {
      if (!ao->cases.empty() && std::find(ao->cases.begin(), ao->cases.end(), c.name) == ao->cases.end())
        continue;
      for (const AccuracyResult& r : measure_accuracy(c, schemes, scales)) results.push_back(accuracy_json(r));
      fmt::print(stderr, "bench accuracy: {} done\n", c.name);
    }
    fmt::print("{}\n", nlohmann::json{{"results", results}}.dump(2));
  });
}

}  // namespace squama::app
