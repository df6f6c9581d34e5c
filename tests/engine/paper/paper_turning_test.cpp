// Paper Sec. 8.2 "Turning": with the square-wave controller frozen, the
// rearward-scaled three-link robot barely turns; optimizing the three scale
// orientations makes it turn (the paper's optimized robot turned 122 deg in
// 10 s), and the optimized design stays good under +-10 deg manufacturing
// errors.
//
// The paper's objective, -cos(heading change), saturates at half a turn and
// counts modulo 360 deg: 42-47% of uniformly random designs already turn
// more than 90 deg by it, and random search reaches 0.998 in 1-7
// evaluations, so it cannot tell a working optimizer from a broken one. This
// test scores the unwrapped rotation instead (three_link_spin.toml: the same
// robot and gait), where turning more keeps paying, and holds the trust
// region against random search on the same seeds and budget.
//
// Measured (40 evaluations, best rotation in deg, seeds 1..10;
// `squama design projects/three_link_spin.toml --compare trust_region,random,bo
//  --seeds 10 --evaluations 40 --seed 1`):
//   trust_region 1112  979 1001 1101  973  970  982 1117 1128 1116  (mean 1048)
//   random        875  798  963 1111  923 1050  875 1030  962  857  (mean  944)
//   bo           1093 1098 1118 1106 1104 1131 1095 1101 1085 1109  (mean 1104)
// The trust region wins 8 of 10 seeds against random (the paper runs 3). On
// seeds 1-3 its mean is 1030 deg against random's 879: the bound, 960 deg,
// sits between. A uniformly random design turns 360 +- 251 deg.
//
// The planar kernel (measured 2026-12-21, same command): random search and
// BO score the same to the digit; the trust region's path parts from
// Simbody's where the chaotic objective (a 1e-9 change of the angles moves a
// score by 4e-5) feeds its GP differently:
//   trust_region 1114  979  938 1076  982  970  982 1117 1128 1116  (mean 1040)
// It wins 7 of 10 against random, and on seeds 1-3 2 of 3 (seed 3: 938
// against 963 deg; Simbody wins it, 1001), mean 1010 deg. The per-seed claim
// does not survive a one-ulp change of the engine; what holds on both is a
// win on 2 of the 3 seeds and the mean above 960 deg.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/design/design_search.h"
#include "engine/model/enum_names.h"
#include "engine/util/angles.h"
#include "engine/util/rng.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;

namespace {

constexpr SimEngine kEngines[] = {SimEngine::simbody, SimEngine::planar_kernel};

DesignRunResult search(const Project& p, const ObjectiveFactory& make, const std::string& method, std::uint64_t seed) {
  DesignSearchOptions o;
  o.method = method;
  o.evaluations = 40;
  o.workers = 2;
  o.seed = seed;
  o.settings = p.optimizer;
  o.out_dir = test::temp_dir("paper_turning_" + method + std::to_string(seed) +
                             name_of(sim_engine_names(), p.sim.engine))
                  .string();
  return run_design_search(p, make, o);
}

double best_score(const DesignRunResult& r) { return r.history[static_cast<size_t>(r.best)].score; }

}  // namespace

TEST_CASE("paper Sec. 8.2 turning: the trust region turns the frozen-gait robot farther than random search, seeds 1-3, on both engines") {
  for (SimEngine engine : kEngines) {
    INFO("engine " << name_of(sim_engine_names(), engine));
    Project p = test::shipped_project("three_link_spin.toml");
    p.sim.engine = engine;
    const ObjectiveFactory make = open_loop_objective(p, test::shipped_scales());
    double tr_mean = 0.0, random_mean = 0.0;
    int wins = 0;
    DesignRunResult first;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const DesignRunResult tr = search(p, make, "trust_region", seed);
      const DesignRunResult rnd = search(p, make, "random", seed);
      INFO("seed " << seed << ": start " << tr.history[0].score << " deg, trust region " << best_score(tr)
                   << " deg, random " << best_score(rnd) << " deg");
      CHECK(tr.history[0].score < 20.0);            // rearward: the start design barely turns (8 deg)
      wins += best_score(tr) > best_score(rnd) ? 1 : 0;  // the same seed and budget
      tr_mean += best_score(tr) / 3.0;
      random_mean += best_score(rnd) / 3.0;
      if (seed == 1) first = tr;
    }
    INFO("mean best rotation: trust region " << tr_mean << " deg, random " << random_mean << " deg");
    CHECK(wins >= 2);        // Simbody 3 of 3, the planar kernel 2 of 3
    CHECK(tr_mean > 960.0);  // measured 1030 (Simbody), 1010 (kernel); random search on these seeds 879

    // Manufacturing errors: uniform +-10 deg per link, 12 trials around seed 1's
    // best design (1112 deg). Measured: mean 1087 deg, worst 1058 deg. A
    // uniformly random design turns 360 +- 251 deg and random search's best on
    // seeds 1-3 averages 879 deg: the bounds sit between.
    std::unique_ptr<DesignObjective> f = make();
    Rng rng(5);
    double mean = 0.0, worst = 1e9;
    for (int t = 0; t < 12; ++t) {
      std::vector<double> d = first.history[static_cast<size_t>(first.best)].orientation;
      for (double& v : d) v += deg_to_rad(20.0 * (rng.uniform() - 0.5));
      const double s = f->score(d).value();
      mean += s / 12.0;
      worst = std::min(worst, s);
    }
    INFO("perturbed: mean " << mean << " deg, worst " << worst << " deg");
    CHECK(mean > 950.0);
    CHECK(worst > 800.0);
  }
}
