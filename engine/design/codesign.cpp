#include "engine/design/codesign.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/design/design_method.h"
#include "engine/design/design_table.h"
#include "engine/design/free_links.h"
#include "engine/design/trust_region.h"
#include "engine/io/json_file.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/evaluate.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "squama-codesign-checkpoint-1";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string canonical(const std::string& m) {
  if (m == "bo_rl") return "bo";
  if (m == "random_rl") return "random";
  if (m == "fixed_rl") return "fixed";
  return m;
}

}  // namespace

CodesignResult run_codesign(const Project& p, const DesignEnvFactory& make_env, const CodesignOptions& o) {
  const std::string method_name = canonical(o.method);
  if (o.designs < 1) throw UserError("designs: must be at least 1");
  if (o.ppo_iterations_per_design < 1) throw UserError("[optimizer] ppo_iterations_per_design: must be at least 1");
  const FreeLinks free(p);
  if (free.empty() && method_name != "fixed")
    throw UserError(p.source_file + ": [design] frozen: every link is frozen; nothing to optimize");
  std::unique_ptr<DesignMethod> method;
  if (method_name != "fixed") method = make_design_method(method_name, free.size(), o.settings, /*local=*/true);

  PpoConfig cfg = o.ppo;
  cfg.total_steps =
      (static_cast<long long>(o.designs) * o.ppo_iterations_per_design + o.warmup_iterations) * cfg.batch();
  const std::vector<double> d0 = free.embed(free.free_part(p.design.orientation));
  int observations = 0, actions = 0;
  {
    std::unique_ptr<Environment> env = make_env(d0);
    observations = env->observation_size();
    actions = env->action_size();
  }
  PpoState st = make_ppo_state(cfg, observations, actions);
  const std::uint64_t eval_seed = cfg.seed + 1'000'003;

  // Resume: the recorded rounds and the controller after the last of them.
  const fs::path dir(o.out_dir), ckpt = dir / "checkpoint.json";
  std::vector<CodesignRecord> cached;
  if (o.resume) {
    if (!fs::exists(ckpt)) throw UserError(ckpt.string() + ": no checkpoint to resume (run without --resume first)");
    const std::string file = ckpt.string();
    const nlohmann::json j = parse_json_text(file, read_file(ckpt));
    auto expect = [&](const char* key, const nlohmann::json& want) {
      if (!j.contains(key) || j[key] != want)
        throw UserError(fmt::format("{}: {}: the checkpoint has {}, this run {} (resume with the same options)", file,
                                    key, j.contains(key) ? j[key].dump() : "nothing", want.dump()));
    };
    expect("format", kFormat);
    expect("method", method_name);
    expect("designs", o.designs);
    expect("ppo_iterations_per_design", o.ppo_iterations_per_design);
    expect("eval_episodes", o.eval_episodes);
    expect("warmup_iterations", o.warmup_iterations);
    for (const auto& r : j.at("records")) {
      CodesignRecord c;
      c.round = r.at("round").get<int>();
      c.orientation = r.at("orientation_rad").get<std::vector<double>>();
      c.score = r.at("score").get<double>();
      const auto& e = r.at("eval");
      c.eval.episodes = e.at("episodes").get<int>();
      c.eval.targets_reached = e.at("targets_reached").get<int>();
      c.eval.success_rate = e.at("success_rate").get<double>();
      c.eval.speed = e.at("speed_m_s").get<double>();
      c.eval.net_speed = e.at("net_speed_m_s").get<double>();
      c.eval.mean_return = e.at("mean_return").get<double>();
      c.control_steps = r.at("control_steps").get<long long>();
      c.wall_seconds = r.at("wall_seconds").get<double>();
      cached.push_back(c);
    }
    std::vector<EnvSlot> slots = make_env_slots(cfg.envs, cfg.seed, [&] { return make_env(d0); });
    std::vector<CurveRow> curves;
    double wall = 0.0;
    restore_checkpoint(file, j.at("ppo"), cfg, st, slots, curves, wall);
  }

  CodesignResult out;
  Rng rng(cfg.seed, 0x5EED);
  PpoScratch scratch;
  double wall = cached.empty() ? 0.0 : cached.back().wall_seconds;
  int best = -1, done_here = 0, iterations_here = 0;
  const auto t_start = std::chrono::steady_clock::now();

  auto write_policy = [&](const fs::path& file) {
    write_file_atomic(file, policy_json(st.ac, st.obs_norm, o.action, o.observation_layout).dump(1) + "\n");
  };
  auto write_outputs = [&](const std::vector<EnvSlot>& slots) {
    write_file_atomic(dir / "design_history.csv", codesign_history_csv(p, out.history));
    const CodesignRecord& b = out.history[static_cast<size_t>(out.best)];
    nlohmann::json bj = {{"orientation_deg", to_degrees(b.orientation)}, {"score", b.score},
                         {"objective", "mean_eval_return"},          {"round", b.round},
                         {"method", method_name},                 {"seed", cfg.seed},
                         {"eval", nav_summary_json(b.eval)}};
    write_file_atomic(dir / "best_design.json", bj.dump(2) + "\n");
    write_policy(dir / "final_policy.json");
    nlohmann::json ck = {{"format", kFormat},
                         {"method", method_name},
                         {"designs", o.designs},
                         {"ppo_iterations_per_design", o.ppo_iterations_per_design},
                         {"eval_episodes", o.eval_episodes},
                         {"warmup_iterations", o.warmup_iterations},
                         {"records", nlohmann::json::array()},
                         {"ppo", checkpoint_json(cfg, st, slots, {}, wall)}};
    for (const CodesignRecord& r : out.history)
      ck["records"].push_back({{"round", r.round},
                               {"orientation_rad", r.orientation},
                               {"score", r.score},
                               {"eval", nav_summary_json(r.eval)},
                               {"control_steps", r.control_steps},
                               {"wall_seconds", r.wall_seconds}});
    write_file_atomic(dir / "checkpoint.json", ck.dump() + "\n");
  };

  // A round's record into the history and its score to the method.
  auto commit = [&](const CodesignRecord& rec) {
    out.history.push_back(rec);
    if (best < 0 || rec.score > out.history[static_cast<size_t>(best)].score) best = rec.round;
    out.best = best;
    if (method) method->observe({free.free_part(rec.orientation)}, {rec.score});
    out.history.back().region_length = method ? method->region_length() : kNaN;
    out.history.back().best_score = out.history[static_cast<size_t>(best)].score;
  };

  for (int round = 0; round < o.designs; ++round) {
    if (o.stop_after > 0 && done_here >= o.stop_after) break;
    std::vector<double> d = d0;
    if (round > 0 && method) d = free.embed(method->propose(1, rng).at(0));
    CodesignRecord rec;
    const bool replay = round < static_cast<int>(cached.size());
    if (replay) {
      rec = cached[static_cast<size_t>(round)];
      if (rec.orientation != d)
        throw UserError(fmt::format("{}: round {}: the replayed design differs from the recorded one (the project, "
                                    "method or seed changed since the checkpoint)",
                                    ckpt.string(), round));
    } else {
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<EnvSlot> slots =
          make_env_slots(cfg.envs, cfg.seed * 1'000'033ULL + static_cast<std::uint64_t>(round), [&] { return make_env(d); });
      const int iterations = o.ppo_iterations_per_design + (round == 0 ? o.warmup_iterations : 0);
      for (int k = 0; k < iterations; ++k) ppo_iteration(st, slots, cfg, o.workers, scratch);
      iterations_here += iterations;
      std::unique_ptr<Environment> env = make_env(d);
      const Evaluation ev =
          evaluate(*env, deterministic_policy(Policy{st.ac, st.obs_norm, o.action}), o.eval_episodes, eval_seed);
      wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rec.round = round;
      rec.orientation = d;
      rec.eval = ev.summary;
      rec.score = ev.summary.mean_return;
      rec.control_steps = st.control_steps;
      rec.wall_seconds = wall;
      ++done_here;
      if (best < 0 || rec.score > out.history[static_cast<size_t>(best)].score) write_policy(dir / "policy.json");
      commit(rec);
      write_outputs(slots);
      if (o.progress) {
        const CodesignRecord& b = out.history[static_cast<size_t>(best)];
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
        std::string line = fmt::format(
            "design {}/{}  steps {}  return {:.3f} (success {:.2f}, speed {:.4f} m/s)  best {:.3f} at ({}) deg",
            round + 1, o.designs, st.control_steps, rec.score, rec.eval.success_rate, rec.eval.speed, b.score,
            degrees_text(b.orientation));
        if (method && std::isfinite(out.history.back().region_length))
          line += fmt::format("  tr {:.3g}", out.history.back().region_length);
        // ETA by PPO iterations still to run (round 0 carries the warm-up).
        const double per_iteration = elapsed / static_cast<double>(iterations_here);
        line += fmt::format("  wall {:.0f} s  ETA {:.0f} s", wall,
                            per_iteration * (o.designs - round - 1) * o.ppo_iterations_per_design);
        o.progress(line);
      }
      continue;
    }
    commit(rec);
  }
  out.finished = static_cast<int>(out.history.size()) >= o.designs;
  return out;
}

std::string codesign_history_csv(const Project& p, const std::vector<CodesignRecord>& history) {
  std::string out = "iteration" + link_degree_header(p) +
                    ",score,best_score,tr_length,success_rate,speed_m_s,targets_reached,control_steps,wall_seconds\n";
  for (const CodesignRecord& r : history)
    out += fmt::format("{}{},{},{},{},{},{},{},{},{:.3f}\n", r.round, degree_cells(r.orientation), csv_number(r.score),
                       csv_number(r.best_score), csv_number(r.region_length), csv_number(r.eval.success_rate),
                       csv_number(r.eval.speed), r.eval.targets_reached, r.control_steps, r.wall_seconds);
  return out;
}

}  // namespace squama
