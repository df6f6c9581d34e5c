// Paper Sec. 8.2 "Turning": with the square-wave controller frozen, the
// rearward-scaled three-link robot barely turns; optimizing the three scale
// orientations (trust region, 40 simulated designs) makes it turn more than
// 90 degrees in 10 s (the paper's optimized robot turned 122 degrees), and
// the optimized design stays good under +-10 degree manufacturing errors.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/design/design_search.h"
#include "engine/util/rng.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;

TEST_CASE("paper Sec. 8.2 turning: optimized orientations turn the frozen-gait robot by more than 90 degrees") {
  const Project p = test::shipped_project("three_link_turning.toml");
  const ObjectiveFactory make = open_loop_objective(p, test::shipped_scales());
  DesignSearchOptions o;
  o.method = "trust_region";
  o.evaluations = 40;
  o.workers = 2;
  o.seed = 1;
  o.out_dir = test::temp_dir("paper_turning").string();
  const DesignRunResult r = run_design_search(p, make, o);
  const double start = r.history[0].score, best = r.history[static_cast<size_t>(r.best)].score;
  INFO("start -cos " << start << ", best -cos " << best);
  CHECK(start < -0.95);                       // rearward: heading within ~18 degrees of the start
  CHECK(best > std::cos(kPi - kPi / 2.0));    // -cos(change) > 0: turned more than 90 degrees (mod 360)
  // Manufacturing errors: uniform +-10 degrees per link, 12 trials, mean score stays above 90 degrees of turn.
  std::unique_ptr<DesignObjective> f = make();
  Rng rng(5);
  double mean = 0.0;
  for (int t = 0; t < 12; ++t) {
    std::vector<double> d = r.history[static_cast<size_t>(r.best)].orientation;
    for (double& v : d) v += deg_to_rad(20.0 * (rng.uniform() - 0.5));
    mean += f->score(d).value() / 12.0;
  }
  INFO("perturbed mean -cos " << mean);
  CHECK(mean > 0.0);
}
