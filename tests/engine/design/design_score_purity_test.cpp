// A design's score is a function of the design alone, on the real simulator:
// every recorded score of a search equals a fresh simulation of that design
// bit for bit, scores do not depend on the order designs are evaluated in,
// and one and two workers give identical histories.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>

#include "engine/design/design_search.h"
#include "engine/sim/simulator.h"
#include "engine/task/open_loop_run.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

// A fresh model and simulator for `orientation`, as `squama simulate --design` builds them.
double fresh_score(Project p, const std::vector<double>& orientation) {
  p.design.orientation = orientation;
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  return objective_score(p, run_open_loop(sim, p.sim.duration, 0.0).summary);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Project spin_project() {
  Project p = test::shipped_project("three_link_spin.toml");
  p.sim.duration = 4.0;  // shorter gait: the same code path, a quarter of the time
  return p;
}

DesignSearchOptions search(int workers, const std::string& dir) {
  DesignSearchOptions o;
  o.method = "random";
  o.evaluations = 7;
  o.batch = 2;
  o.workers = workers;
  o.seed = 3;
  o.out_dir = test::temp_dir(dir).string();
  return o;
}

}  // namespace

TEST_CASE("design score purity: every recorded score equals a fresh simulation of its design, bit for bit") {
  const Project p = spin_project();
  const DesignRunResult r = run_design_search(p, open_loop_objective(p, test::shipped_scales()), search(1, "purity1"));
  REQUIRE(r.history.size() == 7);
  for (const DesignRecord& rec : r.history) {
    INFO("evaluation " << rec.evaluation);
    REQUIRE_FALSE(rec.diverged);
    CHECK(same_bits(rec.score, fresh_score(p, rec.orientation)));
  }
}

TEST_CASE("design score purity: one objective scores designs the same in any order") {
  const Project p = spin_project();
  const std::vector<std::vector<double>> designs = {{0.0, 0.0, 0.0}, {5.36, 2.41, 2.34}, {1.0, 4.0, 2.5}};
  std::unique_ptr<DesignObjective> forward = open_loop_objective(p, test::shipped_scales())();
  std::unique_ptr<DesignObjective> backward = open_loop_objective(p, test::shipped_scales())();
  std::vector<double> a, b;
  for (const auto& d : designs) a.push_back(*forward->score(d));
  for (auto it = designs.rbegin(); it != designs.rend(); ++it) b.push_back(*backward->score(*it));
  std::reverse(b.begin(), b.end());
  for (size_t i = 0; i < designs.size(); ++i) CHECK(same_bits(a[i], b[i]));
  // The designs really differ: the check above is not comparing constants.
  CHECK(std::abs(a[1] - a[0]) > 1.0);
}

TEST_CASE("design score purity: one and two workers give identical histories on a real project") {
  const Project p = spin_project();
  const ObjectiveFactory objective = open_loop_objective(p, test::shipped_scales());
  const DesignRunResult one = run_design_search(p, objective, search(1, "purity_w1"));
  const DesignRunResult two = run_design_search(p, objective, search(2, "purity_w2"));
  REQUIRE(one.history.size() == two.history.size());
  for (size_t i = 0; i < one.history.size(); ++i) {
    CHECK(one.history[i].orientation == two.history[i].orientation);
    CHECK(same_bits(one.history[i].score, two.history[i].score));
  }
  CHECK(one.best == two.best);
}
