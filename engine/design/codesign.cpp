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
#include "engine/design/design_loop.h"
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

DesignRunResult run_codesign(const Project& p, const DesignEnvFactory& make_env, const CodesignOptions& o) {
  const CodesignMethodInfo& info = codesign_method(o.method, "method");
  const std::string method_name = info.name;
  if (o.designs < 1) throw UserError("designs: must be at least 1");
  if (ranks_of(o.group) > 1 && o.method == "command")
    throw UserError("--method command runs one external proposer per run: launch it without mpirun");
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
  int task_actions = 0, observations = 0, actions = 0, design_inputs = 0;
  std::vector<std::string> metric_names;
  {
    const std::unique_ptr<Environment> task = make_env(d0);
    task_actions = task->action_size();
    for (const Metric& m : task->summarize({}, {}).metrics) metric_names.push_back(m.name);
    std::unique_ptr<Environment> env = task_env(d0);
    observations = env->observation_size();
    actions = env->action_size();
    design_inputs = env->design_inputs();
  }
  PpoState st = make_ppo_state(cfg, observations, actions, design_inputs);
  const std::uint64_t eval_seed = cfg.seed + 1'000'003;

  // The shared loop: history, replay, incumbent, files, progress.
  DesignLoopSettings ls;
  ls.format = kFormat;
  ls.identity = {{"command", "codesign"},
                 {"method", method_name},
                 {"seed", o.ppo.seed},
                 {"designs", o.designs},
                 {"ppo_iterations_per_design", o.ppo_iterations_per_design},
                 {"eval_episodes", o.eval_episodes},
                 {"warmup_iterations", o.warmup_iterations}};
  ls.out_dir = o.out_dir;
  ls.resume = o.resume;
  ls.evaluations = o.designs;
  ls.objective = "mean_eval_return";
  ls.progress = o.progress;
  ls.metric_names = metric_names;
  DesignLoop loop(p, ls);
  const fs::path dir(o.out_dir);
  // Resume: the controller after the last recorded round (a controller per
  // design starts afresh every round: nothing to restore).
  if (o.resume && info.shared) {
    const std::string file = (dir / "checkpoint.json").string();
    std::vector<EnvSlot> slots = make_env_slots(cfg.envs, cfg.seed, [&] { return task_env(d0); });
    std::vector<CurveRow> curves;
    double wall = 0.0;
    restore_checkpoint(JsonReader(file, loop.payload(), "payload")["ppo"], cfg, st, slots, curves, wall);
  }

  Rng rng(o.ppo.seed, 0x5EED);
  PpoScratch scratch;
  const int recorded = loop.recorded();
  int done_here = 0, iterations_here = 0;
  long long eval_steps = 0, train_steps = 0;
  double wall = 0.0;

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

  // A round into the history, and its scores to the method: the refreshed
  // incumbents (told again: they replace the older scores) and the new design.
  auto commit = [&](const DesignRecord& rec) {
    std::vector<DesignVector> told;
    std::vector<double> scores;
    for (const auto& [at, score] : rec.refreshed) {
      told.push_back(free.free_part(loop.history()[static_cast<size_t>(at)].orientation));
      scores.push_back(score);
    }
    DesignRecord& back = loop.add(rec);
    told.push_back(free.free_part(back.orientation));
    scores.push_back(back.score);
    if (method) method->observe(told, scores);
    back.region_length = method ? method->region_length() : kNaN;
  };

  for (int round = 0; round < o.designs; ++round) {
    if (o.stop_after > 0 && done_here >= o.stop_after) break;
    const bool replay = round < recorded;
    std::vector<double> d = d0;
    if (round > 0 && method) {
      // A method that is not a function of its Rng (an external program) is
      // not asked again for a recorded round.
      if (replay && !method->replayable()) d = loop.recorded_design(round);
      else d = free.embed(method->propose(1, rng).at(0));
    }
    if (joint && replay) d = loop.recorded_design(round);  // chosen by the policy of its round
    if (replay) {
      const DesignRecord& rec = *loop.replay(round, d);
      train_steps = rec.control_steps;
      eval_steps = rec.eval_control_steps;
      wall = rec.wall_seconds;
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
      st = make_ppo_state(cfg, observations, actions, design_inputs);
      st.control_steps = train_steps;
    }
    for (int k = 0; k < iterations; ++k) {
      ppo_iteration(st, slots, cfg, o.workers, scratch, o.group);
      // Round 0 carries the warm-up: say how it goes (it can be most of a run).
      if (round == 0 && o.warmup_iterations > 0 && o.progress && (k + 1) % 5 == 0 && k + 1 < iterations)
        o.progress(fmt::format("design 1/{}  warm-up: PPO iteration {}/{} on the start design  steps {}", o.designs,
                               k + 1, iterations, st.control_steps));
    }
    train_steps = st.control_steps;
    iterations_here += iterations;
    const Evaluation ev = score_design(d);
    if (joint) d = chosen;
    DesignRecord rec;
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
    if (info.shared && !joint && loop.size() > 0) {
      std::vector<double> trial;
      for (int i = 0; i < loop.size(); ++i) trial.push_back(loop.latest(i));
      std::vector<bool> now(trial.size(), false);
      const int before = loop.best();
      trial.push_back(rec.score);
      now.push_back(true);
      for (int k = 0; k < 3; ++k) {
        size_t b = 0;
        for (size_t i = 1; i < trial.size(); ++i)
          if (trial[i] > trial[b]) b = i;
        if (k == 0 && before >= 0 && loop.history()[static_cast<size_t>(before)].orientation != d)
          b = static_cast<size_t>(before);
        if (now[b]) break;
        const double refreshed = score_design(loop.history()[b].orientation).summary.mean_return;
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
    if (loop.fresh(loop.best())) write_policy(dir / "policy.json");
    write_policy(dir / "final_policy.json");
    loop.write({{"ppo", checkpoint_json(cfg, st, slots, {}, wall)}});
    const DesignRecord& last = loop.history().back();
    std::string head = fmt::format("design {}/{}  steps {}+{}  return {:.3f} ± {:.3f} ({})", round + 1, o.designs,
                                   train_steps, eval_steps, last.score, last.score_se, metrics_text(last.eval));
    for (const auto& [r, score] : last.refreshed) head += fmt::format("  centre r{} now {:.3f}", r, score);
    // ETA by PPO iterations still to run (round 0 carries the warm-up).
    long long left = 0;
    for (int r = round + 1; r < o.designs; ++r) left += share(r);
    loop.progress(head, iterations_here, static_cast<double>(left));
  }
  return loop.result();
}

FinalEvaluation codesign_final_eval(const DesignEnvFactory& make_env, const CodesignOptions& o,
                                    const DesignRunResult& r, const ReferenceEngine& reference, int episodes) {
  const fs::path dir(o.out_dir);
  const DesignRecord& best = r.history.at(static_cast<size_t>(r.best));
  const Policy policy = load_policy((dir / "policy.json").string());
  std::unique_ptr<Environment> env = make_env(best.orientation);
  const Evaluation e = evaluate(*env, deterministic_policy(policy), episodes, o.ppo.seed + 2'000'003);
  nlohmann::json j = task_summary_json(e.summary);
  j["policy"] = "policy.json (deterministic)";
  j["orientation_deg"] = to_degrees(best.orientation);
  j["control_steps"] = e.control_steps;
  FinalEvaluation out{e.summary, std::nullopt};
  if (reference.make_env) {
    std::unique_ptr<Environment> ref = reference.make_env(best.orientation);
    const Evaluation on_ref = evaluate(*ref, deterministic_policy(policy), episodes, o.ppo.seed + 2'000'003);
    out.engine_check = engine_check(e, reference.engine, on_ref, reference.reference_engine);
    j["engine"] = reference.engine;
    j["engine_check"] = out.engine_check->json;
    if (o.progress && !out.engine_check->agree) o.progress(engine_check_warning(*out.engine_check));
  }
  write_file_atomic(dir / "eval.json", j.dump(2) + "\n");
  return out;
}

}  // namespace squama
