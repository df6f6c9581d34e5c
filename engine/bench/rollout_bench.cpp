#include "engine/bench/rollout_bench.h"

#include <chrono>

#include "engine/learn/ppo_update.h"
#include "engine/model/enum_names.h"
#include "engine/problem/navigation_problem.h"

namespace squama {


std::vector<RolloutBenchResult> bench_rollout(const std::string& project_file,
                                              const std::vector<int>& workers, int steps_per_env,
                                              int repeats, const ScaleLibrary& scales, SimEngine engine) {
  NavigationProblem p = load_navigation_problem(project_file, "", scales, engine);
  PpoConfig cfg;
  cfg.steps_per_env = steps_per_env;
  std::vector<RolloutBenchResult> out;
  for (int n : workers) {
    std::vector<EnvSlot> slots = make_env_slots(cfg.envs, cfg.seed, [&] { return p.make_env(); });
    PpoState st =
        make_ppo_state(cfg, slots[0].env->observation_size(), slots[0].env->action_size(),
                       slots[0].env->design_inputs());
    RolloutBuffer buf;
    double best = 1e300, first_reward = 0.0;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      collect_rollout(slots, st.ac, st.obs_norm, st.rewards, {steps_per_env, n, cfg.gamma}, buf);
      best = std::min(best,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (r == 0) first_reward = buf.reward.mean();
    }
    RolloutBenchResult res;
    res.engine = name_of(sim_engine_names(), p.model->engine());
    res.workers = n;
    res.control_steps = long(cfg.envs) * steps_per_env;
    res.control_steps_per_s = res.control_steps / best;
    res.sim_steps_per_s = res.control_steps_per_s * p.model->steps_per_control();
    res.time_step = p.model->project().sim.time_step;
    res.integrator = name_of(integrator_names(), p.model->project().sim.integrator);
    res.mean_reward = first_reward;
    out.push_back(res);
  }
  return out;
}

nlohmann::json rollout_bench_json(const std::vector<RolloutBenchResult>& results) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& r : results)
    arr.push_back({{"engine", r.engine},
                   {"workers", r.workers},
                   {"control_steps_per_s", r.control_steps_per_s},
                   {"sim_steps_per_s", r.sim_steps_per_s},
                   {"control_steps", r.control_steps},
                   {"time_step", r.time_step},
                   {"integrator", r.integrator},
                   {"mean_reward", r.mean_reward}});
  return {{"results", arr}};
}

}  // namespace squama
