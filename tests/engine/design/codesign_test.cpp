// The co-design loop (paper Alg. 2) on a cheap stand-in whose design sets how
// much force the controller's actions produce (best at d = 2 rad): the one
// warm-started controller improves across rounds, the trust region moves
// toward strong designs, the fixed baseline keeps its design, and a stopped
// run resumes to the uninterrupted result.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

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

TEST_CASE("codesign: the trust region moves to strong designs while one controller keeps learning") {
  const CodesignOptions o = options("trust_region", 40, "codesign_tr");
  const DesignRunResult r = run_codesign(one_link(), stand_in(), o);
  REQUIRE(r.history.size() == 40);
  CHECK(r.finished);
  CHECK(r.history[0].orientation[0] == 5.0);
  const DesignRecord& best = r.history[static_cast<size_t>(r.best)];
  INFO("best design " << best.orientation[0] << " rad, return " << best.score << "; start " << r.history[0].score);
  CHECK(gain(best.orientation[0]) > 0.9);       // within ~35 deg of the optimum
  CHECK(best.score > r.history[0].score + 2.0);  // the warm-started controller got much better
  // Later rounds propose strong designs: the mean gain of the last ten beats the first ten.
  double early = 0, late = 0;
  for (int i = 0; i < 10; ++i) early += gain(r.history[i].orientation[0]), late += gain(r.history[30 + i].orientation[0]);
  CHECK(late > early);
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
  CHECK(gain(r.history.back().orientation[0]) > gain(5.0) + 0.2);  // the policy moved the design toward strong ones
  // policy.json is the task controller (the point mass's 4 inputs, 2 actions),
  // joint_policy.json the whole joint policy (the stage input in front).
  const Policy control = load_policy((fs::path(o.out_dir) / "policy.json").string());
  const Policy whole = load_policy((fs::path(o.out_dir) / "joint_policy.json").string());
  CHECK(control.ac.observations() == 4);
  CHECK(control.ac.actions() == 2);
  CHECK(whole.ac.observations() == 5);
}
