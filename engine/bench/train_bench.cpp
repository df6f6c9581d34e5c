#include "engine/bench/train_bench.h"

#include <chrono>
#include <limits>

#include "engine/learn/ppo_update.h"
#include "engine/model/enum_names.h"
#include "engine/problem/navigation_problem.h"

namespace squama {

std::vector<TrainBenchResult> bench_train(const std::string& project_file,
                                          const std::vector<int>& workers, int iterations,
                                          const ScaleLibrary& scales, SimEngine engine) {
  NavigationProblem p = load_navigation_problem(project_file, "", scales, engine);
  PpoConfig cfg;
  cfg.total_steps = static_cast<long long>(cfg.envs) * cfg.steps_per_env * iterations;
  std::vector<TrainBenchResult> out;
  for (int n : workers) {
    std::vector<EnvSlot> slots = make_env_slots(cfg.envs, cfg.seed, [&] { return p.make_env(); });
    PpoState st = make_ppo_state(cfg, slots[0].env->observation_size(), slots[0].env->action_size(),
                                 slots[0].env->design_inputs());
    PpoScratch scratch;
    TrainBenchResult r;
    r.engine = name_of(sim_engine_names(), p.model->engine());
    r.workers = n;
    r.iterations = iterations;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < iterations; ++i) {
      IterationStats it = ppo_iteration(st, slots, cfg, n, scratch);
      r.rollout_seconds += it.rollout_seconds;
      r.update_seconds += it.update_seconds;
      r.last_mean_return = it.summary.episodes > 0 ? it.summary.mean_return
                                                   : std::numeric_limits<double>::quiet_NaN();
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.control_steps = st.control_steps;
    r.control_steps_per_s = r.control_steps / r.seconds;
    r.update_us_per_sample = 1e6 * r.update_seconds / (double(r.control_steps) * cfg.epochs);
    out.push_back(r);
  }
  return out;
}

nlohmann::json train_bench_json(const std::vector<TrainBenchResult>& results) {
  nlohmann::json arr = nlohmann::json::array();
  for (const TrainBenchResult& r : results) {
    nlohmann::json ret = r.last_mean_return;
    if (r.last_mean_return != r.last_mean_return) ret = nullptr;
    arr.push_back({{"engine", r.engine},
                   {"workers", r.workers},
                   {"iterations", r.iterations},
                   {"control_steps", r.control_steps},
                   {"seconds", r.seconds},
                   {"control_steps_per_s", r.control_steps_per_s},
                   {"rollout_seconds", r.rollout_seconds},
                   {"update_seconds", r.update_seconds},
                   {"update_fraction", r.update_seconds / r.seconds},
                   {"update_us_per_sample_epoch", r.update_us_per_sample},
                   {"last_mean_return", ret}});
  }
  return {{"results", arr}};
}

}  // namespace squama
