// Design searches on a synthetic periodic objective (cheap, known optimum):
// the trust region finds the optimum and beats random search on the same
// budget, NLopt improves on its start, results do not depend on the worker
// count, a stopped search resumes to the identical result, frozen links stay
// put and a diverging design is recorded without ending the search.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "engine/design/design_search.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

// sum_i cos(d_i - c_i): maximum = number of links, at c.
const std::vector<double> kOptimum{4.4, 1.3, 2.7};

class Bowl final : public DesignObjective {
 public:
  explicit Bowl(bool diverge_near_pi = false) : diverge_(diverge_near_pi) {}
  std::optional<double> score(const std::vector<double>& d) override {
    if (diverge_ && std::abs(std::remainder(d[0] - kPi, 2 * kPi)) < 0.6) return std::nullopt;
    double s = 0.0;
    for (size_t i = 0; i < d.size(); ++i) s += std::cos(d[i] - kOptimum[i]);
    return s;
  }

 private:
  bool diverge_;
};

Project three_links() {
  Project p;
  p.name = "bowl";
  p.source_file = "bowl.toml";
  p.links.resize(3);
  for (size_t i = 0; i < 3; ++i) p.links[i].name = "l" + std::to_string(i);
  p.design.orientation = {0.0, 0.0, 0.0};
  p.design.frozen = {false, false, false};
  return p;
}

DesignSearchOptions options(const std::string& method, int evaluations, const std::string& dir) {
  DesignSearchOptions o;
  o.method = method;
  o.evaluations = evaluations;
  o.seed = 7;
  o.out_dir = (test::temp_dir(dir)).string();
  o.control_steps_per_evaluation = 20;
  o.settings.trust_region.candidates = 256;  // TuRBO's 100 per dimension, rounded: keeps the suite fast
  return o;
}

ObjectiveFactory bowl(bool diverge = false) {
  return [diverge] { return std::make_unique<Bowl>(diverge); };
}

double best_score(const DesignRunResult& r) { return r.history[static_cast<size_t>(r.best)].score; }

}  // namespace

TEST_CASE("design search: the trust region finds the optimum and beats random search on the same budget") {
  const Project p = three_links();
  const DesignSearchOptions o = options("trust_region", 60, "ds_tr");
  const DesignRunResult tr = run_design_search(p, bowl(), o);
  const DesignRunResult rnd = run_design_search(p, bowl(), options("random", 60, "ds_random"));
  REQUIRE(tr.history.size() == 60);
  CHECK(tr.finished);
  CHECK(tr.history[0].orientation == p.design.orientation);  // evaluation 0: the project's design
  CHECK(best_score(tr) > 2.97);                              // within ~8 deg of the optimum per link
  CHECK(best_score(tr) > best_score(rnd) + 0.1);
  for (size_t i = 0; i < 3; ++i)
    CHECK(std::abs(std::remainder(tr.history[static_cast<size_t>(tr.best)].orientation[i] - kOptimum[i], 2 * kPi)) <
          0.25);
  // The history is monotone in best_score and counts control steps.
  for (size_t i = 1; i < tr.history.size(); ++i) CHECK(tr.history[i].best_score >= tr.history[i - 1].best_score);
  CHECK(tr.history.back().control_steps == 60 * 20);
  const std::string csv = read_file(fs::path(o.out_dir) / "design_history.csv");
  CHECK(csv.rfind("iteration,evaluation,restart,l0_deg,l1_deg,l2_deg,score,score_se,centre,centre_score,best_score,tr_side_deg,diverged,control_steps", 0) == 0);
}

// Best score on the bowl (maximum 3), seeds 1..20, measured by the hidden
// "[.baseline]" case below:
//                 30 evaluations          60 evaluations
//   bo            2.935 - 2.992           2.970 - 2.998
//   trust_region  2.940 - 2.998           2.993 - 2.99998
//   random        1.461 - 2.861           1.783 - 2.861
// The bounds (BO 2.9 in 30, COBYLA 2.9 in 40, the trust region 2.97 in 60)
// lie above every random search.
TEST_CASE("design search: global BO and NLopt come closer to the optimum than any random search of the same budget") {
  const Project p = three_links();
  const DesignRunResult bo = run_design_search(p, bowl(), options("bo", 30, "ds_bo"));
  CHECK(best_score(bo) > 2.9);
  DesignSearchOptions o = options("nlopt", 40, "ds_nlopt");
  o.batch = 1;
  o.settings.nlopt_algorithm = "LN_COBYLA";
  const DesignRunResult nl = run_design_search(p, bowl(), o);
  CHECK(nl.history.size() == 40);
  CHECK(best_score(nl) > 2.9);  // from the cut torus's middle, COBYLA converges
  o.settings.nlopt_algorithm = "LD_LBFGS";
  CHECK_THROWS_AS(run_design_search(p, bowl(), o), UserError);  // needs gradients
}

TEST_CASE("design search: one and two workers give the same history") {
  const Project p = three_links();
  DesignSearchOptions one = options("trust_region", 24, "ds_w1"), two = options("trust_region", 24, "ds_w2");
  two.workers = 2;
  const DesignRunResult a = run_design_search(p, bowl(), one), b = run_design_search(p, bowl(), two);
  REQUIRE(a.history.size() == b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i) {
    CHECK(a.history[i].orientation == b.history[i].orientation);
    CHECK(a.history[i].score == b.history[i].score);
  }
}

TEST_CASE("design search: a stopped search resumes to the uninterrupted result") {
  const Project p = three_links();
  for (const char* method : {"trust_region", "nlopt"}) {
    INFO(method);
    DesignSearchOptions whole = options(method, 25, std::string("ds_whole_") + method);
    DesignSearchOptions part = options(method, 25, std::string("ds_part_") + method);
    if (std::string(method) == "nlopt") whole.batch = part.batch = 1;
    const DesignRunResult full = run_design_search(p, bowl(), whole);
    part.stop_after = 9;
    const DesignRunResult first = run_design_search(p, bowl(), part);
    CHECK_FALSE(first.finished);
    CHECK(first.history.size() == 9);
    part.stop_after = 0;
    part.resume = true;
    const DesignRunResult rest = run_design_search(p, bowl(), part);
    CHECK(rest.finished);
    REQUIRE(rest.history.size() == full.history.size());
    for (size_t i = 0; i < full.history.size(); ++i) {
      CHECK(rest.history[i].orientation == full.history[i].orientation);
      CHECK(rest.history[i].score == full.history[i].score);
    }
    CHECK(read_file(fs::path(part.out_dir) / "best_design.json") == read_file(fs::path(whole.out_dir) / "best_design.json"));
  }
  // Resuming with another seed is refused, naming the field.
  DesignSearchOptions other = options("trust_region", 25, "ds_seed");
  run_design_search(p, bowl(), other);
  other.resume = true;
  other.seed = 8;
  try {
    run_design_search(p, bowl(), other);
    FAIL("resumed with another seed");
  } catch (const UserError& e) {
    CHECK(std::string(e.what()).find("checkpoint.json: seed") != std::string::npos);
  }
}

TEST_CASE("design search: frozen links keep their orientation") {
  Project p = three_links();
  p.design.orientation = {0.0, 1.0, 0.0};
  p.design.frozen = {false, true, false};
  const DesignRunResult r = run_design_search(p, bowl(), options("trust_region", 20, "ds_frozen"));
  for (const DesignRecord& rec : r.history) CHECK(rec.orientation[1] == 1.0);
  p.design.frozen = {true, true, true};
  CHECK_THROWS_AS(run_design_search(p, bowl(), options("trust_region", 5, "ds_all_frozen")), UserError);
}

TEST_CASE("design search: a diverging design is recorded and the search goes on") {
  Project p = three_links();
  p.design.orientation = {kPi, 0.0, 0.0};  // the start itself diverges
  const DesignSearchOptions o = options("trust_region", 30, "ds_diverge");
  const DesignRunResult r = run_design_search(p, bowl(true), o);
  CHECK(r.history.size() == 30);
  CHECK(r.history[0].diverged);
  CHECK(std::isnan(r.history[0].score));
  CHECK_FALSE(r.history[static_cast<size_t>(r.best)].diverged);
  CHECK(best_score(r) > 2.5);
  const std::string csv = read_file(fs::path(o.out_dir) / "design_history.csv");
  CHECK(csv.find(",,") != std::string::npos);  // the diverged score is an empty cell
}

// The measurements behind the bounds above (hidden; prints one line per method and budget).
TEST_CASE("design search baselines: best bowl score per method over 20 seeds", "[.baseline]") {
  const Project p = three_links();
  for (const char* m : {"bo", "random", "trust_region"})
    for (int evaluations : {30, 60}) {
      std::cout << m << ", " << evaluations << " evaluations:";
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        DesignSearchOptions o = options(m, evaluations, std::string("ds_baseline_") + m);
        o.seed = seed;
        std::cout << " " << best_score(run_design_search(p, bowl(), o));
      }
      std::cout << "\n";
    }
}
