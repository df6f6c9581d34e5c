// The loop that design search and co-design share: any task plugs in with its
// own metrics, refreshed scores move the incumbent, and a resume must match
// the run it continues.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/design/codesign.h"
#include "engine/design/design_loop.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

// Not a navigation task: a cart on a line pushed by its action for 2 s; the
// design sets how much of the push becomes motion (best at d = 1 rad).
// Reward: displacement [m]. Its metrics are its own: distance and top speed.
class Sprint final : public Environment {
 public:
  explicit Sprint(const std::vector<double>& d) : gain_(0.2 + std::cos(d[0] - 1.0) + 1.0) {}
  int observation_size() const override { return 2; }
  int action_size() const override { return 1; }
  double control_period() const override { return 0.1; }
  double body_length() const override { return 1.0; }
  void reset(Rng& rng) override {
    x_ = 0.0, v_ = 0.1 * (rng.uniform() - 0.5), t_ = 0.0, top_ = 0.0, steps_ = 0;
  }
  void observe(double* obs) const override { obs[0] = v_, obs[1] = t_; }
  StepResult step(const double* a, Rng&) override {
    const double before = x_;
    v_ += 0.1 * (gain_ * std::clamp(a[0], -1.0, 1.0) - 0.5 * v_);
    x_ += 0.1 * v_;
    t_ += 0.1;
    top_ = std::max(top_, std::abs(v_));
    return {x_ - before, false, ++steps_ >= 20};
  }
  EpisodeMetrics metrics() const override { return {{x_, top_}, t_, false}; }
  TaskSummary summarize(const std::vector<EpisodeMetrics>& e, const std::vector<double>& returns) const override {
    TaskSummary s = summary_base(e, returns);
    double distance = 0, top = 0, seconds = 0;
    for (const EpisodeMetrics& m : e) distance += m.sums[0], top = std::max(top, m.sums[1]), seconds += m.seconds;
    s.metrics = {{"distance_m", e.empty() ? 0.0 : distance / static_cast<double>(e.size())},
                 {"top_speed_m_s", top},
                 {"mean_speed_m_s", seconds > 0 ? distance / seconds : 0.0}};
    return s;
  }

 private:
  double gain_, x_ = 0, v_ = 0, t_ = 0, top_ = 0;
  int steps_ = 0;
};

Project one_link() {
  Project p;
  p.name = "sprint";
  p.source_file = "sprint.toml";
  p.links.resize(1);
  p.links[0].name = "body";
  p.design.orientation = {4.0};
  p.design.frozen = {false};
  return p;
}

CodesignOptions sprint_options(const std::string& dir) {
  CodesignOptions o;
  o.designs = 4;
  o.ppo_iterations_per_design = 1;
  o.eval_episodes = 2;
  o.ppo.seed = 2;
  o.ppo.envs = 2;
  o.ppo.steps_per_env = 64;
  o.ppo.minibatches = 4;
  o.settings.trust_region.candidates = 64;
  o.out_dir = test::temp_dir(dir).string();
  return o;
}

DesignEnvFactory sprint() {
  return [](const std::vector<double>& d) { return std::make_unique<Sprint>(d); };
}

DesignLoopSettings loop_settings(const std::string& dir, int evaluations) {
  DesignLoopSettings s;
  s.format = "test-loop-1";
  s.identity = {{"method", "m"}, {"seed", 1}};
  s.out_dir = test::temp_dir(dir).string();
  s.evaluations = evaluations;
  s.objective = "test";
  return s;
}

DesignRecord scored(double orientation, double score, std::vector<std::pair<int, double>> refreshed = {}) {
  DesignRecord r;
  r.orientation = {orientation};
  r.score = score;
  r.refreshed = std::move(refreshed);
  return r;
}

}  // namespace

TEST_CASE("design loop: co-design runs a task that is not navigation, with its own metrics in every file") {
  const CodesignOptions o = sprint_options("loop_sprint");
  const DesignRunResult r = run_codesign(one_link(), sprint(), o);
  REQUIRE(r.finished);
  REQUIRE(r.history.size() == 4);
  for (const DesignRecord& rec : r.history) {
    CHECK(rec.eval.find("distance_m"));
    CHECK(rec.eval.find("success_rate") == nullptr);
    CHECK(rec.score == Approx(rec.eval["distance_m"]));  // the return is the distance
  }
  const std::string csv = read_file(fs::path(o.out_dir) / "design_history.csv");
  CHECK(csv.find(",diverged,distance_m,top_speed_m_s,mean_speed_m_s,diverged_episodes,control_steps,") !=
        std::string::npos);
  const nlohmann::json best = nlohmann::json::parse(read_file(fs::path(o.out_dir) / "best_design.json"));
  CHECK(best["eval"].contains("top_speed_m_s"));
  CHECK(best["score"].get<double>() == r.history.back().best_score);  // the incumbent's latest score

  // Stopped after two rounds and resumed: the same files as the uninterrupted run.
  CodesignOptions part = sprint_options("loop_sprint_resumed");
  part.stop_after = 2;
  REQUIRE_FALSE(run_codesign(one_link(), sprint(), part).finished);
  part.stop_after = 0;
  part.resume = true;
  const DesignRunResult resumed = run_codesign(one_link(), sprint(), part);
  REQUIRE(resumed.finished);
  for (size_t i = 0; i < r.history.size(); ++i) {
    CHECK(resumed.history[i].orientation == r.history[i].orientation);
    CHECK(resumed.history[i].score == r.history[i].score);
    CHECK(resumed.history[i].eval["top_speed_m_s"] == r.history[i].eval["top_speed_m_s"]);
  }
}

TEST_CASE("design loop: a refreshed score replaces the older one, so the incumbent can change") {
  const Project p = one_link();  // the loop keeps a reference
  DesignLoop loop(p, loop_settings("loop_refresh", 3));
  loop.add(scored(0.0, 5.0));
  loop.add(scored(1.0, 4.0));
  CHECK(loop.best() == 0);
  // Evaluation 0 re-scored lower at evaluation 2: the best is now evaluation 1.
  const DesignRecord& third = loop.add(scored(2.0, 3.0, {{0, 2.0}}));
  CHECK(loop.best() == 1);
  CHECK(third.best_score == 4.0);
  CHECK(loop.latest(0) == 2.0);
  CHECK(loop.fresh(0));
  CHECK_FALSE(loop.fresh(1));
  CHECK(loop.done());
}

TEST_CASE("design loop: a diverged design has no score and is never the incumbent") {
  const Project p = one_link();
  DesignLoop loop(p, loop_settings("loop_diverged", 2));
  DesignRecord bad = scored(0.0, std::nan(""));
  bad.diverged = true;
  loop.add(bad);
  CHECK(loop.best() == -1);
  loop.add(scored(1.0, -3.0));
  CHECK(loop.best() == 1);
  CHECK(loop.worst() == -3.0);
}

TEST_CASE("design loop: a resume must match the identity and the recorded designs, with located errors") {
  DesignLoopSettings s = loop_settings("loop_resume", 3);
  const Project p = one_link();
  {
    DesignLoop loop(p, s);
    loop.add(scored(0.5, 1.0));
    loop.write({{"extra", 7}});
  }
  s.resume = true;
  DesignLoop resumed(p, s);
  CHECK(resumed.recorded() == 1);
  CHECK(resumed.payload()["extra"] == 7);
  REQUIRE(resumed.replay(0, {0.5}));
  CHECK(resumed.replay(0, {0.5})->score == 1.0);
  CHECK(resumed.replay(1, {0.5}) == nullptr);
  CHECK_THROWS_WITH(resumed.replay(0, {0.6}), Catch::Contains("evaluation 0: the replayed design differs"));

  DesignLoopSettings other = s;
  other.identity["seed"] = 2;
  CHECK_THROWS_WITH(DesignLoop(p, other), Catch::Contains("checkpoint.json: seed: the checkpoint has 1, this run 2"));

  const fs::path file = fs::path(s.out_dir) / "checkpoint.json";
  nlohmann::json j = nlohmann::json::parse(read_file(file));
  j["records"][0]["control_steps"] = "many";
  write_file_atomic(file, j.dump());
  CHECK_THROWS_AS(DesignLoop(p, s), UserError);
  CHECK_THROWS_WITH(DesignLoop(p, s), Catch::Contains("records[0].control_steps: expected an integer"));
}

TEST_CASE("design loop: a resumed record must carry the task's own metrics (fuzz finding: a renamed one was exit 1)") {
  CodesignOptions o = sprint_options("loop_sprint_renamed");
  o.stop_after = 1;
  run_codesign(one_link(), sprint(), o);
  const fs::path file = fs::path(o.out_dir) / "checkpoint.json";
  nlohmann::json j = nlohmann::json::parse(read_file(file));
  j["records"][0]["eval"]["metrics"][1][0] = "speed_m_s";
  write_file_atomic(file, j.dump());
  o.stop_after = 0;
  o.resume = true;
  CHECK_THROWS_WITH(run_codesign(one_link(), sprint(), o),
                    Catch::Contains("records[0].eval.metrics: expected the task's metrics [distance_m, top_speed_m_s, "
                                    "mean_speed_m_s], found [distance_m, speed_m_s, mean_speed_m_s]"));
}
