// The co-design loop (paper Alg. 2) on a cheap stand-in whose design sets how
// much force the controller's actions produce (best at d = 2 rad): the one
// warm-started controller improves across rounds, the trust region moves
// toward strong designs, the fixed baseline keeps its design, and a stopped
// run resumes to the uninterrupted result.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/design/codesign.h"
#include "engine/task/point_mass_navigation.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;

namespace {

double gain(double d) { return 0.25 + 0.75 * 0.5 * (1.0 + std::cos(d - 2.0)); }

DesignEnvFactory stand_in() {
  return [](const std::vector<double>& d) { return std::make_unique<PointMassNavigation>(gain(d[0])); };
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
  const CodesignResult r = run_codesign(one_link(), stand_in(), o);
  REQUIRE(r.history.size() == 40);
  CHECK(r.finished);
  CHECK(r.history[0].orientation[0] == 5.0);
  const CodesignRecord& best = r.history[static_cast<size_t>(r.best)];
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
  const CodesignResult r = run_codesign(one_link(), stand_in(), options("fixed", 6, "codesign_fixed"));
  for (const CodesignRecord& rec : r.history) CHECK(rec.orientation[0] == 5.0);
  CHECK(r.history.back().control_steps == 6 * 512);
}

TEST_CASE("codesign: a stopped run resumes to the uninterrupted result") {
  const CodesignOptions whole = options("trust_region", 8, "codesign_whole");
  const CodesignResult full = run_codesign(one_link(), stand_in(), whole);
  CodesignOptions part = options("trust_region", 8, "codesign_part");
  part.stop_after = 5;
  const CodesignResult first = run_codesign(one_link(), stand_in(), part);
  CHECK_FALSE(first.finished);
  part.stop_after = 0;
  part.resume = true;
  const CodesignResult rest = run_codesign(one_link(), stand_in(), part);
  REQUIRE(rest.history.size() == full.history.size());
  for (size_t i = 0; i < full.history.size(); ++i) {
    CHECK(rest.history[i].orientation == full.history[i].orientation);
    CHECK(rest.history[i].score == full.history[i].score);
  }
  for (const char* f : {"policy.json", "final_policy.json"})
    CHECK(read_file(std::filesystem::path(part.out_dir) / f) == read_file(std::filesystem::path(whole.out_dir) / f));
}
