#include "engine/learn/train_run.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "engine/io/json_file.h"
#include "engine/util/atomic_file.h"

namespace squama {

TrainRunResult train_run(const PpoConfig& cfg,
                         const std::function<std::unique_ptr<Environment>()>& make_env,
                         const TrainRunOptions& opt) {
  namespace fs = std::filesystem;
  std::vector<EnvSlot> slots = make_env_slots(cfg.envs, cfg.seed, make_env);
  TrainRunResult out{
      make_ppo_state(cfg, slots[0].env->observation_size(), slots[0].env->action_size(),
                     slots[0].env->design_inputs()), {}, {}, std::nullopt, false};
  PpoState& st = out.state;
  double wall = 0.0;
  const fs::path dir(opt.out_dir);
  const fs::path ckpt = dir / "checkpoint.json";
  if (opt.resume && fs::exists(ckpt)) {
    const std::string file = ckpt.string();
    const nlohmann::json doc = read_json_file(file);
    restore_checkpoint(JsonReader(file, doc), cfg, st, slots, out.curves, wall);
  }
  auto write_policy = [&] {
    write_file_atomic(
        dir / "policy.json",
        policy_json(st.ac, st.obs_norm, opt.action, opt.observation_layout).dump(1) + "\n");
  };
  PpoScratch scratch;
  const bool writer = rank_of(opt.group) == 0;
  const int iterations = cfg.iterations();
  int done_here = 0;
  while (st.iteration < iterations && (opt.stop_after <= 0 || done_here < opt.stop_after)) {
    const auto t0 = std::chrono::steady_clock::now();
    IterationStats it = ppo_iteration(st, slots, cfg, opt.workers, scratch, opt.group);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++done_here;
    const TaskSummary& n = it.summary;
    out.curves.push_back({st.iteration, st.control_steps, n.mean_return, n.metrics, n.episodes, wall});
    if (writer && !opt.out_dir.empty()) {
      write_file_atomic(dir / "curves.csv", curves_csv(out.curves));
      write_policy();
      write_file_atomic(ckpt, checkpoint_json(cfg, st, slots, out.curves, wall).dump() + "\n");
    }
    if (writer && opt.progress) {
      const double eta = wall / st.iteration * (iterations - st.iteration);
      opt.progress(
          fmt::format("iter {}/{}  steps {}  {}  lr {:.2e}  wall {:.0f} s  ETA {:.0f} s", st.iteration,
                      iterations, st.control_steps, summary_text(n), it.learning_rate, wall, eta));
    }
  }
  out.finished = st.iteration >= iterations;
  if (!out.finished) return out;
  Policy policy{st.ac, st.obs_norm, opt.action};
  std::unique_ptr<Environment> env = make_env();
  out.eval = evaluate(*env, deterministic_policy(policy), opt.eval_episodes, opt.eval_seed);
  if (opt.make_reference_env) {
    std::unique_ptr<Environment> ref = opt.make_reference_env();
    const Evaluation on_ref = evaluate(*ref, deterministic_policy(policy), opt.eval_episodes, opt.eval_seed);
    out.engine_check = engine_check(out.eval, opt.engine, on_ref, opt.reference_engine);
    if (writer && opt.progress && !out.engine_check->agree) opt.progress(engine_check_warning(*out.engine_check));
  }
  if (writer && !opt.out_dir.empty()) {
    write_policy();
    nlohmann::json e = task_summary_json(out.eval.summary);
    e["policy"] = "deterministic (actor mean)";
    e["seed"] = opt.eval_seed;
    e["control_steps_trained"] = st.control_steps;
    e["wall_seconds_training"] = wall;
    if (!opt.engine.empty()) e["engine"] = opt.engine;
    if (out.engine_check) e["engine_check"] = out.engine_check->json;
    e.update(opt.eval_extra);
    write_file_atomic(dir / "eval.json", e.dump(2) + "\n");
  }
  return out;
}

}  // namespace squama
