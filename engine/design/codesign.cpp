#include "engine/design/codesign.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/model/codesign_method.h"
#include "engine/design/command_proposer.h"
#include "engine/design/design_method.h"
#include "engine/design/design_table.h"
#include "engine/design/free_links.h"
#include "engine/design/trust_region.h"
#include "engine/io/json_file.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/evaluate.h"
#include "engine/task/design_stage.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "squama-codesign-checkpoint-3";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

CodesignResult run_codesign(const Project& p, const DesignEnvFactory& make_env, const CodesignOptions& o) {
  const CodesignMethodInfo& info = codesign_method(o.method, "method");
  const std::string method_name = info.name;
  if (o.designs < 1) throw UserError("designs: must be at least 1");
  if (o.ppo_iterations_per_design < 1) throw UserError("[optimizer] ppo_iterations_per_design: must be at least 1");
  const FreeLinks free(p);
  if (free.empty() && info.method != CodesignMethod::fixed_rl)
    throw UserError(p.source_file + ": [design] frozen: every link is frozen; nothing to optimize");
  std::unique_ptr<DesignMethod> method;
  OptimizerSettings settings = o.settings;
  settings.trust_region = with_defaults(settings.trust_region, codesign_region_defaults());
  if (info.method == CodesignMethod::command) {
    if (o.proposer.command.empty())
      throw UserError(p.source_file + ": [optimizer] external_command: method 'command' needs the program to run");
    CommandProposerSettings cs = o.proposer;
    cs.work_dir = (fs::path(o.out_dir) / "proposer").string();
    for (int i = 0; i < static_cast<int>(p.links.size()); ++i)
      if (i >= static_cast<int>(p.design.frozen.size()) || !p.design.frozen[static_cast<size_t>(i)])
        cs.free_links.push_back(p.links[static_cast<size_t>(i)].name);
    method = make_command_proposer(cs);
  } else if (*info.proposer) {
    method = make_design_method(info.proposer, free.size(), settings, /*local=*/true);
  }

  // The budget: every method trains designs x ppo_iterations_per_design +
  // warmup_iterations PPO iterations. A shared controller anneals over all of
  // them; a controller per design (bo_rl, random_rl) gets an equal share,
  // from scratch, and anneals over its own.
  const long long total_iterations = static_cast<long long>(o.designs) * o.ppo_iterations_per_design + o.warmup_iterations;
  auto share = [&](int round) -> int {
    if (info.shared) return o.ppo_iterations_per_design + (round == 0 ? o.warmup_iterations : 0);
    return static_cast<int>(total_iterations / o.designs + (round < total_iterations % o.designs ? 1 : 0));
  };
  PpoConfig cfg = o.ppo;
  cfg.total_steps = (info.shared ? total_iterations : share(0)) * cfg.batch();
  const std::vector<double> d0 = free.embed(free.free_part(p.design.orientation));
  // BodyGen-MLP trains on episodes that open with a design stage.
  const bool joint = info.method == CodesignMethod::bodygen_mlp;
  auto task_env = [&](const std::vector<double>& d) -> std::unique_ptr<Environment> {
    if (joint) return std::make_unique<DesignStageEnvironment>(make_env(d0), free.indices(), d0);
    return make_env(d);
  };
  const int task_actions = make_env(d0)->action_size();
  int observations = 0, actions = 0, design_inputs = 0;
  {
    std::unique_ptr<Environment> env = task_env(d0);
    observations = env->observation_size();
    actions = env->action_size();
    design_inputs = env->design_inputs();
  }
  PpoState st = make_ppo_state(cfg, observations, actions, design_inputs);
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
    try {
    for (const auto& r : j.at("records")) {
      CodesignRecord c;
      c.round = r.at("round").get<int>();
      c.orientation = r.at("orientation_rad").get<std::vector<double>>();
      if (c.orientation.size() != p.links.size())
        throw UserError(fmt::format("{}: records[{}].orientation_rad: expected {} numbers (one per link), found {}",
                                    file, cached.size(), p.links.size(), c.orientation.size()));
      for (double v : c.orientation)
        if (!std::isfinite(v))
          throw UserError(fmt::format("{}: records[{}].orientation_rad: expected finite numbers", file, cached.size()));
      c.score = r.at("score").get<double>();
      c.score_se = r.at("score_se").get<double>();
      for (const auto& f : r.at("refreshed")) {
        const int at = f.at(0).get<int>();
        if (at < 0 || at >= static_cast<int>(cached.size()))
          throw UserError(fmt::format("{}: records[{}].refreshed: round {} is not an earlier round", file, cached.size(), at));
        c.refreshed.emplace_back(at, f.at(1).get<double>());
      }
      c.eval_control_steps = r.at("eval_control_steps").get<long long>();
      c.eval = task_summary_from_record(r.at("eval"), fmt::format("{}: records[{}].eval", file, cached.size()));
      c.control_steps = r.at("control_steps").get<long long>();
      c.wall_seconds = r.at("wall_seconds").get<double>();
      if (c.round != static_cast<int>(cached.size()) || !std::isfinite(c.score) || c.control_steps < 0 ||
          c.eval_control_steps < 0 || (!cached.empty() && c.control_steps < cached.back().control_steps))
        throw UserError(fmt::format("{}: records[{}]: round, score or step counts are not what squama codesign writes "
                                    "(round {}, score {}, control_steps {})",
                                    file, cached.size(), c.round, c.score, c.control_steps));
      cached.push_back(c);
    }
    } catch (const nlohmann::json::exception& e) {
      throw UserError(fmt::format("{}: records: {} (expected what squama codesign writes; delete the folder or run "
                                  "without --resume)", file, e.what()));
    }
    std::vector<EnvSlot> slots = make_env_slots(cfg.envs, cfg.seed, [&] { return task_env(d0); });
    std::vector<CurveRow> curves;
    double wall = 0.0;
    // A controller per design starts afresh every round: nothing to restore.
    if (info.shared) restore_checkpoint(file, j.at("ppo"), cfg, st, slots, curves, wall);
  }

  CodesignResult out;
  Rng rng(o.ppo.seed, 0x5EED);
  PpoScratch scratch;
  double wall = cached.empty() ? 0.0 : cached.back().wall_seconds;
  int done_here = 0, iterations_here = 0;
  const auto t_start = std::chrono::steady_clock::now();
  // Each evaluated design's latest score: refreshed ones replace older ones.
  std::vector<double> latest;
  std::vector<bool> fresh;  // scored by the current controller
  long long eval_steps = cached.empty() ? 0 : cached.back().eval_control_steps;
  long long train_steps = cached.empty() ? 0 : cached.back().control_steps;

  auto incumbent = [&]() {
    int b = -1;
    for (size_t i = 0; i < latest.size(); ++i)
      if (b < 0 || latest[i] > latest[static_cast<size_t>(b)]) b = static_cast<int>(i);
    return b;
  };
  // BodyGen-MLP: the design its deterministic policy chooses (set by score_design).
  std::vector<double> chosen = d0;
  auto score_design = [&](const std::vector<double>& d) {
    std::unique_ptr<Environment> env = task_env(d);
    Evaluation ev = evaluate(*env, deterministic_policy(Policy{st.ac, st.obs_norm, o.action}), o.eval_episodes, eval_seed);
    if (joint) chosen = static_cast<const DesignStageEnvironment&>(*env).design();
    eval_steps += ev.control_steps;
    return ev;
  };

  // The task controller: for BodyGen-MLP the control part of the joint policy
  // (without the stage input, whose value is 0 after the design stage, and
  // the design-only actions), so policy.json drives the chosen design in
  // `squama eval`, `render`, `gui` and `deploy`; joint_policy.json is all of it.
  auto write_policy = [&](const fs::path& file) {
    if (!joint) {
      write_file_atomic(file, policy_json(st.ac, st.obs_norm, o.action, o.observation_layout).dump(1) + "\n");
      return;
    }
    ObsNormalizer n = st.obs_norm;
    const Eigen::Index k = n.stats.mean.size() - 1;
    n.stats.mean = Eigen::VectorXd(st.obs_norm.stats.mean.tail(k));
    n.stats.var = Eigen::VectorXd(st.obs_norm.stats.var.tail(k));
    n.fixed.erase(n.fixed.begin());
    write_file_atomic(file, policy_json(sub_actor_critic(st.ac, 1, task_actions), n, o.action, o.observation_layout)
                                    .dump(1) +
                                "\n");
    ActionScaling raw;
    raw.scale.assign(static_cast<size_t>(actions), 1.0);
    raw.offset.assign(static_cast<size_t>(actions), 0.0);
    write_file_atomic(fs::path(file).parent_path() / ("joint_" + fs::path(file).filename().string()),
                      policy_json(st.ac, st.obs_norm, raw, nlohmann::json::array()).dump(1) + "\n");
  };
  auto write_outputs = [&](const std::vector<EnvSlot>& slots) {
    write_file_atomic(dir / "design_history.csv", codesign_history_csv(p, out.history));
    const CodesignRecord& b = out.history[static_cast<size_t>(out.best)];
    nlohmann::json bj = {{"orientation_deg", to_degrees(b.orientation)}, {"orientation_rad", b.orientation},
                         {"score", latest[static_cast<size_t>(out.best)]},
                         {"objective", "mean_eval_return"},          {"round", b.round},
                         {"method", method_name},                 {"seed", o.ppo.seed},
                         {"eval", task_summary_json(b.eval)}};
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
    for (const CodesignRecord& r : out.history) {
      nlohmann::json refreshed = nlohmann::json::array();
      for (const auto& [round, score] : r.refreshed) refreshed.push_back({round, score});
      ck["records"].push_back({{"round", r.round},
                               {"orientation_rad", r.orientation},
                               {"score", r.score},
                               {"score_se", r.score_se},
                               {"refreshed", refreshed},
                               {"eval", task_summary_record(r.eval)},
                               {"control_steps", r.control_steps},
                               {"eval_control_steps", r.eval_control_steps},
                               {"wall_seconds", r.wall_seconds}});
    }
    write_file_atomic(dir / "checkpoint.json", ck.dump() + "\n");
  };

  // A round into the history, and its scores to the method: the refreshed
  // incumbents (told again: they replace the older scores) and the new design.
  auto commit = [&](const CodesignRecord& rec) {
    std::vector<DesignVector> told;
    std::vector<double> scores;
    std::fill(fresh.begin(), fresh.end(), false);
    for (const auto& [round, score] : rec.refreshed) {
      latest[static_cast<size_t>(round)] = score;
      fresh[static_cast<size_t>(round)] = true;
      told.push_back(free.free_part(out.history[static_cast<size_t>(round)].orientation));
      scores.push_back(score);
    }
    out.history.push_back(rec);
    latest.push_back(rec.score);
    fresh.push_back(true);
    told.push_back(free.free_part(rec.orientation));
    scores.push_back(rec.score);
    if (method) method->observe(told, scores);
    out.best = incumbent();
    CodesignRecord& back = out.history.back();
    back.region_length = method ? method->region_length() : kNaN;
    back.best_score = latest[static_cast<size_t>(out.best)];
  };

  for (int round = 0; round < o.designs; ++round) {
    if (o.stop_after > 0 && done_here >= o.stop_after) break;
    const bool replay = round < static_cast<int>(cached.size());
    std::vector<double> d = d0;
    if (round > 0 && method) {
      // A method that is not a function of its Rng (an external program) is
      // not asked again for a recorded round.
      if (replay && !method->replayable()) d = cached[static_cast<size_t>(round)].orientation;
      else d = free.embed(method->propose(1, rng).at(0));
    }
    if (joint && replay) d = cached[static_cast<size_t>(round)].orientation;  // chosen by the policy of its round
    CodesignRecord rec;
    if (replay) {
      rec = cached[static_cast<size_t>(round)];
      if (rec.orientation != d)
        throw UserError(fmt::format("{}: round {}: the replayed design differs from the recorded one (the project, "
                                    "method or seed changed since the checkpoint)",
                                    ckpt.string(), round));
      commit(rec);
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<EnvSlot> slots =
        make_env_slots(cfg.envs, o.ppo.seed * 1'000'033ULL + static_cast<std::uint64_t>(round), [&] { return task_env(d); });
    const int iterations = share(round);
    if (!info.shared) {
      // A new controller, trained from scratch on this design alone.
      cfg.total_steps = static_cast<long long>(iterations) * cfg.batch();
      cfg.seed = o.ppo.seed * 1'000'039ULL + static_cast<std::uint64_t>(round);
      const long long before = train_steps;
      st = make_ppo_state(cfg, observations, actions, design_inputs);
      st.control_steps = before;
    }
    for (int k = 0; k < iterations; ++k) ppo_iteration(st, slots, cfg, o.workers, scratch);
    train_steps = st.control_steps;
    iterations_here += iterations;
    const Evaluation ev = score_design(d);
    if (joint) d = chosen;
    rec.round = round;
    rec.orientation = d;
    rec.eval = ev.summary;
    rec.score = ev.summary.mean_return;
    rec.score_se = ev.return_standard_error();
    // The controller improves from round to round, so an incumbent scored
    // rounds ago was scored by a weaker one: every round the incumbent is
    // re-scored (on the same episodes) by the controller that scored the new
    // design, so the method compares the two by one controller; and again
    // for whichever design then has the best stale score, until the best
    // score is a current one (at most 3 re-scorings a round).
    // (BodyGen-MLP has no incumbent to re-score: its rows are checkpoints of
    // one joint policy, which chooses the design itself.)
    if (info.shared && !joint && !latest.empty()) {
      std::vector<double> trial = latest;
      std::vector<bool> now(latest.size(), false);
      const int before = incumbent();
      trial.push_back(rec.score);
      now.push_back(true);
      for (int k = 0; k < 3; ++k) {
        size_t b = 0;
        for (size_t i = 1; i < trial.size(); ++i)
          if (trial[i] > trial[b]) b = i;
        if (k == 0 && out.history[static_cast<size_t>(before)].orientation != d) b = static_cast<size_t>(before);
        if (now[b]) break;
        const double refreshed = score_design(out.history[b].orientation).summary.mean_return;
        rec.refreshed.emplace_back(static_cast<int>(b), refreshed);
        trial[b] = refreshed;
        now[b] = true;
      }
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rec.control_steps = train_steps;
    rec.eval_control_steps = eval_steps;
    rec.wall_seconds = wall;
    ++done_here;
    commit(rec);
    // policy.json: the controller that gave the best design its (current) score.
    if (fresh[static_cast<size_t>(out.best)]) write_policy(dir / "policy.json");
    write_outputs(slots);
    if (o.progress) {
      const CodesignRecord& b = out.history[static_cast<size_t>(out.best)];
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      std::string line = fmt::format(
          "design {}/{}  steps {}+{}  return {:.3f} ± {:.3f} ({})", round + 1, o.designs, train_steps, eval_steps,
          rec.score, rec.score_se, metrics_text(rec.eval));
      for (const auto& [r, score] : rec.refreshed) line += fmt::format("  centre r{} now {:.3f}", r, score);
      line += fmt::format("  best {:.3f} at ({}) deg", latest[static_cast<size_t>(out.best)],
                          degrees_text(b.orientation));
      if (method && std::isfinite(out.history.back().region_length))
        line += fmt::format("  tr {:.3g} deg", rad_to_deg(out.history.back().region_length));
      // ETA by PPO iterations still to run (round 0 carries the warm-up).
      const double per_iteration = elapsed / static_cast<double>(iterations_here);
      long long left = 0;
      for (int r = round + 1; r < o.designs; ++r) left += share(r);
      line += fmt::format("  wall {:.0f} s  ETA {:.0f} s", wall, per_iteration * static_cast<double>(left));
      o.progress(line);
    }
  }
  out.finished = static_cast<int>(out.history.size()) >= o.designs;
  return out;
}

TaskSummary codesign_final_eval(const DesignEnvFactory& make_env, const CodesignOptions& o, const CodesignResult& r,
                               int episodes) {
  const fs::path dir(o.out_dir);
  const CodesignRecord& best = r.history.at(static_cast<size_t>(r.best));
  const Policy policy = load_policy((dir / "policy.json").string());
  std::unique_ptr<Environment> env = make_env(best.orientation);
  const Evaluation e = evaluate(*env, deterministic_policy(policy), episodes, o.ppo.seed + 2'000'003);
  nlohmann::json j = task_summary_json(e.summary);
  j["policy"] = "policy.json (deterministic)";
  j["orientation_deg"] = to_degrees(best.orientation);
  j["control_steps"] = e.control_steps;
  write_file_atomic(dir / "eval.json", j.dump(2) + "\n");
  return e.summary;
}

std::string codesign_history_csv(const Project& p, const std::vector<CodesignRecord>& history) {
  std::string out = "iteration" + link_degree_header(p) + ",score,score_se,centre,centre_score,best_score,tr_side_deg";
  if (!history.empty())
    for (const Metric& m : history[0].eval.metrics) out += "," + m.name;
  out += ",diverged_episodes,control_steps,eval_control_steps,wall_seconds\n";
  for (const CodesignRecord& r : history) {
    // The last incumbent re-scored this round (empty when none was).
    const std::string centre = r.refreshed.empty() ? "," : fmt::format("{},{}", r.refreshed.back().first,
                                                                       csv_number(r.refreshed.back().second));
    out += fmt::format("{}{},{},{},{},{},{}", r.round, degree_cells(r.orientation), csv_number(r.score),
                       csv_number(r.score_se), centre, csv_number(r.best_score), csv_number(rad_to_deg(r.region_length)));
    for (const Metric& m : r.eval.metrics) out += "," + csv_number(m.value);
    out += fmt::format(",{},{},{},{:.3f}\n", r.eval.diverged, r.control_steps, r.eval_control_steps, r.wall_seconds);
  }
  return out;
}

}  // namespace squama
