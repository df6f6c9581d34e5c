// The baseline comparison's numbers: per-method best-score statistics,
// evaluations to the common target, and best-so-far curves.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/design/design_comparison.h"

using namespace squama;

namespace {

ComparisonRun run(const std::string& method, std::uint64_t seed, const std::vector<double>& scores) {
  ComparisonRun r{method, seed, {}};
  for (size_t i = 0; i < scores.size(); ++i) {
    DesignRecord rec;
    rec.evaluation = static_cast<int>(i);
    rec.diverged = std::isnan(scores[i]);
    rec.score = scores[i];
    rec.wall_seconds = 0.5 * static_cast<double>(i + 1);
    r.result.history.push_back(rec);
    if (!rec.diverged && (r.result.history[static_cast<size_t>(r.result.best)].diverged ||
                          rec.score > r.result.history[static_cast<size_t>(r.result.best)].score))
      r.result.best = static_cast<int>(i);
  }
  return r;
}

}  // namespace

TEST_CASE("design comparison: per-method statistics and evaluations to within 5% of the overall best") {
  const double nan = std::nan("");
  const std::vector<ComparisonRun> runs = {run("a", 1, {1, 5, 9, 10}), run("a", 2, {2, 9.6, 9.7, 9.8}),
                                           run("b", 1, {nan, 3, 4, 4}), run("b", 2, {1, 2, 8, 6})};
  CHECK(comparison_target(runs) == Approx(9.5));
  const std::vector<MethodSummary> s = summarize_comparison(runs);
  REQUIRE(s.size() == 2);
  CHECK(s[0].method == "a");
  CHECK(s[0].mean_best == Approx(9.9));
  CHECK(s[0].std_best == Approx(std::sqrt(0.02)));
  CHECK(s[0].min_best == 9.8);
  CHECK(s[0].mean_evaluations_to_target == Approx(3.0));  // evaluations 4 and 2
  CHECK(s[0].mean_wall_seconds == Approx(2.0));
  CHECK(s[1].mean_best == Approx(6.0));
  CHECK(std::isnan(s[1].mean_evaluations_to_target));  // never within 5%
  const std::string md = comparison_markdown(runs, "score");
  CHECK(md.find("| a | 2 | 9.9 ± 0.14 | 9.8 | 10 | 3.0 |") != std::string::npos);
  CHECK(md.find("not every run") != std::string::npos);
  const std::string curves = best_so_far_csv(runs);
  CHECK(curves.rfind("evaluation,a_mean,a_min,a_max,b_mean,b_min,b_max\n1,1.5,1,2,1,1,1\n2,7.3,5,9.6,2.5,2,3\n", 0) == 0);
  const std::string csv = comparison_csv(runs);
  CHECK(csv.find("b,1,4,2,4,,2.000\n") != std::string::npos);  // the first best (ties keep the earliest)
}
