// Honest baselines on one budget: several design methods, each repeated over
// seeds, summarized as a table (best score mean, std, range; evaluations to
// come within 5% of the best any run found) and as best-so-far curves per
// method (mean, min, max over seeds) that the curves view plots.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/design/design_search.h"

namespace squama {

struct ComparisonRun {
  std::string method;
  std::uint64_t seed = 0;
  DesignRunResult result;
};

struct MethodSummary {
  std::string method;
  int runs = 0;
  double mean_best = 0.0, std_best = 0.0, min_best = 0.0, max_best = 0.0;
  double mean_evaluations_to_target = 0.0;  // NaN when a run never got there
  double mean_wall_seconds = 0.0;
};

// The level every run is measured against: 5% of |best| below the best score of all runs.
double comparison_target(const std::vector<ComparisonRun>& runs);

// One summary per method, in first-appearance order.
std::vector<MethodSummary> summarize_comparison(const std::vector<ComparisonRun>& runs);

// comparison.csv: method, seed, best_score, best_evaluation, evaluations, evaluations_to_target, wall_seconds
std::string comparison_csv(const std::vector<ComparisonRun>& runs);
// comparison.md: the summary table, with the objective and budget in its caption.
std::string comparison_markdown(const std::vector<ComparisonRun>& runs, const std::string& objective);
// best_so_far.csv: evaluation, then <method>_mean, <method>_min, <method>_max per method.
std::string best_so_far_csv(const std::vector<ComparisonRun>& runs);

}  // namespace squama
