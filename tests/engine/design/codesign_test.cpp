// The co-design loop (paper Alg. 2) on a cheap stand-in whose design sets how
// much force the controller's actions produce (best at d = 2 rad): the one
// warm-started controller improves across rounds, the trust region moves
// toward strong designs, the fixed baseline keeps its design, and a stopped
// run resumes to the uninterrupted result.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "engine/design/codesign.h"
#include "engine/learn/policy_json.h"
#include "engine/task/point_mass_navigation.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

double gain(double d) { return 0.25 + 0.75 * 0.5 * (1.0 + std::cos(d - 2.0)); }

DesignEnvFactory stand_in() {
  return [](const std::vector<double>& d) {
    return std::make_unique<PointMassNavigation>([](const std::vector<double>& x) { return gain(x[0]); }, d);
  };
}

Project one_link() {
  Project p;
  p.name = "stand_in";
  p.source_file = "stand_in.toml";
  p.links.resize(1);
  p.links[0].name = "body";
  p.design.orientation = {5.0};  // gain 0.25 + 0.375 (1 + cos 3) = 0.254: a poor start
  p.design.frozen = {false};
  return p;
}

CodesignOptions options(const std::string& method, int designs, const std::string& dir) {
  CodesignOptions o;
  o.method = method;
  o.designs = designs;
  o.ppo_iterations_per_design = 1;
  o.eval_episodes = 4;
  o.ppo.seed = 4;
  o.ppo.envs = 4;
  o.ppo.steps_per_env = 128;
  o.ppo.minibatches = 8;
  o.settings.trust_region.candidates = 128;
  o.out_dir = test::temp_dir(dir).string();
  return o;
}

}  // namespace

// Measured on this stand-in, 40 rounds, seeds 4 (the test's), 1, 2, 3, 5, by
// the hidden "[.baseline]" case at the end of this file:
//                    mean gain, last 10 rounds    mean return, last 10    best return
//   trust_region     0.99 0.98 1.00 0.67 0.98     10.4 10.9 10.6 7.3 10.4  10.8 11.0 10.6 9.5 10.4
//   random_shared    0.71 0.52 0.65 0.71 0.66      8.1  7.5  8.2 7.7  8.0   9.4  6.5 10.4 9.4  7.2
//   fixed_rl         0.25 (the start design)       5.0  5.0  4.4 4.4  4.3   5.1  4.8  4.4 4.4  4.3
// Random proposals with the same warm-started controller (random_shared)
// also find a strong design by luck (best gain 0.9998 at seed 4), so the test
// asks what only a working trust region does: propose strong designs late
// (bound 0.85: random stays at the circle's mean gain, 0.625, and at most
// 0.71) and keep the controller good on them (bound 9.5 against random's 8.1
// on the same seed), and beat random's best on the same seed.
TEST_CASE("codesign: the trust region moves to strong designs while one controller keeps learning, unlike random proposals") {
  const CodesignOptions o = options("trust_region", 40, "codesign_tr");
  const DesignRunResult r = run_codesign(one_link(), stand_in(), o);
  const DesignRunResult rnd = run_codesign(one_link(), stand_in(), options("random_shared", 40, "codesign_random"));
  REQUIRE(r.history.size() == 40);
  REQUIRE(rnd.history.size() == 40);
  CHECK(r.finished);
  CHECK(r.history[0].orientation[0] == 5.0);
  const DesignRecord& best = r.history[static_cast<size_t>(r.best)];
  const DesignRecord& rnd_best = rnd.history[static_cast<size_t>(rnd.best)];
  auto late = [](const DesignRunResult& h, auto value) {
    double sum = 0;
    for (size_t i = 30; i < 40; ++i) sum += value(h.history[i]) / 10.0;
    return sum;
  };
  auto late_gain = [&](const DesignRunResult& h) { return late(h, [](const DesignRecord& d) { return gain(d.orientation[0]); }); };
  auto late_return = [&](const DesignRunResult& h) { return late(h, [](const DesignRecord& d) { return d.score; }); };
  INFO("trust region: best design " << best.orientation[0] << " rad, return " << best.score << " (start "
                                    << r.history[0].score << "), last 10 rounds gain " << late_gain(r) << ", return "
                                    << late_return(r));
  INFO("random_shared: best return " << rnd_best.score << ", last 10 rounds gain " << late_gain(rnd) << ", return "
                                     << late_return(rnd));
  CHECK(gain(best.orientation[0]) > 0.9);  // within ~35 deg of the optimum
  CHECK(best.score > rnd_best.score);      // measured 10.8 against 9.4
  CHECK(best.score > 8.0);                 // the fixed start design's controller reaches 5.1
  CHECK(late_gain(r) > 0.85);
  CHECK(late_gain(rnd) < 0.85);
  CHECK(late_return(r) > 9.5);
  CHECK(r.history.back().control_steps == 40 * 512);
  for (const char* f : {"design_history.csv", "best_design.json", "policy.json", "final_policy.json", "checkpoint.json"})
    CHECK(std::filesystem::exists(std::filesystem::path(o.out_dir) / f));
}

TEST_CASE("codesign: the fixed baseline trains on the start design only, on the same budget") {
  const DesignRunResult r = run_codesign(one_link(), stand_in(), options("fixed", 6, "codesign_fixed"));
  for (const DesignRecord& rec : r.history) CHECK(rec.orientation[0] == 5.0);
  CHECK(r.history.back().control_steps == 6 * 512);
}

TEST_CASE("codesign: a stopped run resumes to the uninterrupted result") {
  const CodesignOptions whole = options("trust_region", 8, "codesign_whole");
  const DesignRunResult full = run_codesign(one_link(), stand_in(), whole);
  CodesignOptions part = options("trust_region", 8, "codesign_part");
  part.stop_after = 5;
  const DesignRunResult first = run_codesign(one_link(), stand_in(), part);
  CHECK_FALSE(first.finished);
  part.stop_after = 0;
  part.resume = true;
  const DesignRunResult rest = run_codesign(one_link(), stand_in(), part);
  REQUIRE(rest.history.size() == full.history.size());
  for (size_t i = 0; i < full.history.size(); ++i) {
    CHECK(rest.history[i].orientation == full.history[i].orientation);
    CHECK(rest.history[i].score == full.history[i].score);
  }
  for (const char* f : {"policy.json", "final_policy.json"})
    CHECK(read_file(std::filesystem::path(part.out_dir) / f) == read_file(std::filesystem::path(whole.out_dir) / f));
}

TEST_CASE("codesign: every method spends the same training budget, and evaluation steps are counted") {
  // 6 designs x 1 iteration + 2 warm-up = 8 iterations of 512 control steps.
  for (const char* m : {"trust_region", "bo_shared", "random_shared", "bo_rl", "random_rl", "fixed_rl", "bodygen_mlp"}) {
    INFO(m);
    CodesignOptions o = options(m, 6, std::string("codesign_budget_") + m);
    o.warmup_iterations = 2;
    const DesignRunResult r = run_codesign(one_link(), stand_in(), o);
    REQUIRE(r.history.size() == 6);
    CHECK(r.history.back().control_steps == 8 * 512);
    // Every round scores its design on the evaluation episodes; shared
    // controllers also re-score the incumbent.
    CHECK(r.history.back().eval_control_steps >= 6 * o.eval_episodes * 60);
    if (std::string(m) == "bo_rl" || std::string(m) == "random_rl") {
      // A controller per design, an equal share: 2, 2, 1, 1, 1, 1 iterations.
      CHECK(r.history[0].control_steps == 2 * 512);
      CHECK(r.history[1].control_steps == 4 * 512);
      CHECK(r.history[2].control_steps == 5 * 512);
      for (const DesignRecord& rec : r.history) CHECK(rec.refreshed.empty());
    } else if (std::string(m) == "bodygen_mlp") {
      for (const DesignRecord& rec : r.history) CHECK(rec.refreshed.empty());  // no incumbent to re-score
    } else if (std::string(m) != "fixed_rl") {
      CHECK(r.history[0].control_steps == 3 * 512);  // the warm-up on the start design
      for (size_t i = 1; i < r.history.size(); ++i) CHECK(r.history[i].refreshed.size() >= 1);  // the incumbent re-scored
    }
  }
}

TEST_CASE("codesign: an external proposer drives the shared controller, and a resumed run does not ask it again") {
  const std::string script = (test::source_dir() / "scripts/proposers/local_step.py").string();
  CodesignOptions o = options("command", 4, "codesign_command");
  o.proposer.command = "python3 '" + script + "' --step 30";
  o.proposer.problem = {{"robot", {{"links", {{{"name", "body"}, {"start_orientation_deg", 286.5}}}}}}};
  o.stop_after = 3;
  const DesignRunResult first = run_codesign(one_link(), stand_in(), o);
  CHECK(first.history.size() == 3);
  for (size_t i = 1; i < 3; ++i)
    CHECK(std::abs(wrap_pi(first.history[i].orientation[0] - first.history[i - 1].orientation[0])) <= 2 * deg_to_rad(30));
  // Resume with a program that counts its calls: only the one new round asks.
  const fs::path calls = fs::path(o.out_dir) / "calls.txt";
  o.proposer.command = "echo x >> '" + calls.string() + "'; python3 '" + script + "' --step 30";
  o.stop_after = 0;
  o.resume = true;
  const DesignRunResult rest = run_codesign(one_link(), stand_in(), o);
  REQUIRE(rest.history.size() == 4);
  for (size_t i = 0; i < 3; ++i) CHECK(rest.history[i].orientation == first.history[i].orientation);
  CHECK(read_file(calls) == "x\n");
  CHECK(fs::exists(fs::path(o.out_dir) / "proposer" / "round_3.json"));
}

TEST_CASE("codesign: unknown and ambiguous method names are user errors listing the methods") {
  CHECK_THROWS_WITH(run_codesign(one_link(), stand_in(), options("annealing", 2, "codesign_bad")),
                    Catch::Contains("unknown co-design method 'annealing'") && Catch::Contains("bo_rl"));
  CHECK_THROWS_WITH(run_codesign(one_link(), stand_in(), options("bo", 2, "codesign_bad")),
                    Catch::Contains("ambiguous") && Catch::Contains("bo_shared"));
  CHECK_THROWS_WITH(run_codesign(one_link(), stand_in(), options("command", 2, "codesign_bad")),
                    Catch::Contains("needs the program"));
}

TEST_CASE("codesign: BodyGen-MLP's policy chooses the design in a design stage and learns to favour strong ones") {
  // One PPO over episodes that open with a design stage: the design of each
  // row is what the deterministic policy chooses then. The stand-in's gain
  // is best at d = 2 rad; the start (5 rad) is the worst region.
  CodesignOptions o = options("bodygen_mlp", 30, "codesign_bodygen");
  o.action = joint_limit_scaling({-1.0, -1.0}, {1.0, 1.0});
  const DesignRunResult r = run_codesign(one_link(), stand_in(), o);
  REQUIRE(r.history.size() == 30);
  CHECK(r.history.back().control_steps == 30 * 512);
  const DesignRecord& best = r.history[static_cast<size_t>(r.best)];
  INFO("best design " << best.orientation[0] << " rad (gain " << gain(best.orientation[0]) << "), return " << best.score);
  // The policy moves its design toward strong ones: measured, the gain of the
  // chosen design rises from 0.25 to 0.98, 0.91 on average over the last 10
  // rows. A policy whose design output were ignored stays at 0.25; one that
  // chose uniformly at random would average 0.625 (SE 0.08 over 10).
  double late = 0;
  for (size_t i = 20; i < 30; ++i) late += gain(r.history[i].orientation[0]) / 10.0;
  INFO("mean gain of the last 10 chosen designs " << late);
  CHECK(late > 0.8);
  // policy.json is the task controller (the point mass's 4 inputs, 2 actions),
  // joint_policy.json the whole joint policy (the stage input in front).
  const Policy control = load_policy((fs::path(o.out_dir) / "policy.json").string());
  const Policy whole = load_policy((fs::path(o.out_dir) / "joint_policy.json").string());
  CHECK(control.ac.observations() == 4);
  CHECK(control.ac.actions() == 2);
  CHECK(whole.ac.observations() == 5);
}

// The measurements behind the co-design bounds (hidden; one line per method and seed).
TEST_CASE("codesign baselines: the trust region against random proposals and the fixed design", "[.baseline]") {
  for (const char* m : {"trust_region", "random_shared", "fixed_rl"})
    for (std::uint64_t seed : {4u, 1u, 2u, 3u, 5u}) {
      CodesignOptions o = options(m, 40, std::string("codesign_baseline_") + m);
      o.ppo.seed = seed;
      const DesignRunResult r = run_codesign(one_link(), stand_in(), o);
      double late_gain = 0, late_return = 0;
      for (size_t i = 30; i < 40; ++i) {
        late_gain += gain(r.history[i].orientation[0]) / 10.0;
        late_return += r.history[i].score / 10.0;
      }
      std::cout << m << " seed " << seed << ": last 10 rounds gain " << late_gain << ", return " << late_return
                << "; best return " << r.history[static_cast<size_t>(r.best)].score << "\n";
    }
}
