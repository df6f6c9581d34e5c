// Small-sample statistics for study summaries (squama batch): mean and
// sample standard deviation, Welch's two-sample t-test and the Mann-Whitney U
// test with its exact distribution (the honest one for n = 3 per group: its
// smallest two-sided p-value is then 0.1).
#pragma once

#include <vector>

namespace squama {

double mean_of(const std::vector<double>& x);
// Sample standard deviation (n - 1); 0 for fewer than two values.
double sample_std(const std::vector<double>& x);

struct WelchTest {
  double t = 0.0;         // (mean a - mean b) / sqrt(var a / n a + var b / n b)
  double df = 0.0;        // Welch-Satterthwaite degrees of freedom
  double p = 1.0;         // two-sided
  double hedges_g = 0.0;  // standardized mean difference (pooled sd), small-sample corrected
  bool defined = false;   // false when a group has < 2 values or both variances are 0
};
WelchTest welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

struct MannWhitneyTest {
  double u = 0.0;              // U of group a: pairs (a_i > b_j) + half the ties
  double p = 1.0;              // two-sided, exact over all rank assignments (ties: mid-ranks)
  double rank_biserial = 0.0;  // 2 U / (n a n b) - 1, in [-1, 1]: +1 when every a beats every b
  double min_p = 1.0;          // the smallest two-sided p these group sizes allow
  bool defined = false;        // false when a group is empty
};
MannWhitneyTest mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b);

// Two-sided tail probability of Student's t distribution: P(|T| >= |t|).
double student_t_two_sided_p(double t, double df);
// The regularized incomplete beta function I_x(a, b).
double incomplete_beta(double a, double b, double x);

}  // namespace squama
