#include "engine/design/design_comparison.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace squama {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double best_of(const ComparisonRun& r) { return r.result.history[static_cast<size_t>(r.result.best)].score; }

// The running best after each evaluation (NaN until a finite score).
std::vector<double> best_so_far(const ComparisonRun& r) {
  std::vector<double> out;
  double best = kNaN;
  for (const DesignRecord& rec : r.result.history) {
    if (!rec.diverged && (std::isnan(best) || rec.score > best)) best = rec.score;
    out.push_back(best);
  }
  return out;
}

double evaluations_to(const ComparisonRun& r, double target) {
  const std::vector<double> b = best_so_far(r);
  for (size_t i = 0; i < b.size(); ++i)
    if (b[i] >= target) return static_cast<double>(i + 1);
  return kNaN;
}

std::vector<std::string> methods_of(const std::vector<ComparisonRun>& runs) {
  std::vector<std::string> m;
  for (const ComparisonRun& r : runs)
    if (std::find(m.begin(), m.end(), r.method) == m.end()) m.push_back(r.method);
  return m;
}

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string(); }

}  // namespace

double comparison_target(const std::vector<ComparisonRun>& runs) {
  double best = -std::numeric_limits<double>::infinity();
  for (const ComparisonRun& r : runs) best = std::max(best, best_of(r));
  return best - 0.05 * std::abs(best);
}

std::vector<MethodSummary> summarize_comparison(const std::vector<ComparisonRun>& runs) {
  const double target = comparison_target(runs);
  std::vector<MethodSummary> out;
  for (const std::string& m : methods_of(runs)) {
    MethodSummary s;
    s.method = m;
    std::vector<double> bests;
    double to_target = 0.0;
    bool all_reached = true;
    for (const ComparisonRun& r : runs) {
      if (r.method != m) continue;
      bests.push_back(best_of(r));
      const double e = evaluations_to(r, target);
      all_reached = all_reached && std::isfinite(e);
      to_target += e;
      s.mean_wall_seconds += r.result.history.back().wall_seconds;
    }
    s.runs = static_cast<int>(bests.size());
    const double n = static_cast<double>(s.runs);
    for (double b : bests) s.mean_best += b / n;
    for (double b : bests) s.std_best += (b - s.mean_best) * (b - s.mean_best);
    s.std_best = s.runs > 1 ? std::sqrt(s.std_best / (n - 1.0)) : 0.0;
    s.min_best = *std::min_element(bests.begin(), bests.end());
    s.max_best = *std::max_element(bests.begin(), bests.end());
    s.mean_evaluations_to_target = all_reached ? to_target / n : kNaN;
    s.mean_wall_seconds /= n;
    out.push_back(s);
  }
  return out;
}

std::string comparison_csv(const std::vector<ComparisonRun>& runs) {
  const double target = comparison_target(runs);
  std::string out = "method,seed,best_score,best_evaluation,evaluations,evaluations_to_target,wall_seconds\n";
  for (const ComparisonRun& r : runs)
    out += fmt::format("{},{},{},{},{},{},{:.3f}\n", r.method, r.seed, num(best_of(r)), r.result.best,
                       r.result.history.size(), num(evaluations_to(r, target)), r.result.history.back().wall_seconds);
  return out;
}

std::string comparison_markdown(const std::vector<ComparisonRun>& runs, const std::string& objective) {
  const std::vector<MethodSummary> s = summarize_comparison(runs);
  const size_t evaluations = runs.empty() ? 0 : runs.front().result.history.size();
  std::string out = fmt::format(
      "Best `{}` after {} evaluations (the project's design first), over {} seed(s) per method; "
      "\"to target\": evaluations until a run scores {} or more (within 5% of the best of all runs).\n\n",
      objective, evaluations, s.empty() ? 0 : s.front().runs, num(comparison_target(runs)));
  out += "| method | runs | best (mean ± std) | min | max | evaluations to target | wall s per run |\n";
  out += "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const MethodSummary& m : s)
    out += fmt::format("| {} | {} | {:.4g} ± {:.2g} | {:.4g} | {:.4g} | {} | {:.1f} |\n", m.method, m.runs, m.mean_best,
                       m.std_best, m.min_best, m.max_best,
                       std::isfinite(m.mean_evaluations_to_target) ? fmt::format("{:.1f}", m.mean_evaluations_to_target)
                                                                   : std::string("not every run"),
                       m.mean_wall_seconds);
  return out;
}

std::string best_so_far_csv(const std::vector<ComparisonRun>& runs) {
  const std::vector<std::string> methods = methods_of(runs);
  size_t n = 0;
  for (const ComparisonRun& r : runs) n = std::max(n, r.result.history.size());
  std::string out = "evaluation";
  for (const std::string& m : methods) out += fmt::format(",{0}_mean,{0}_min,{0}_max", m);
  out += "\n";
  std::vector<std::vector<double>> curves;
  for (const ComparisonRun& r : runs) curves.push_back(best_so_far(r));
  for (size_t i = 0; i < n; ++i) {
    out += std::to_string(i + 1);
    for (const std::string& m : methods) {
      double sum = 0.0, lo = kNaN, hi = kNaN;
      int count = 0;
      for (size_t k = 0; k < runs.size(); ++k) {
        if (runs[k].method != m || i >= curves[k].size() || std::isnan(curves[k][i])) continue;
        const double v = curves[k][i];
        sum += v, ++count;
        lo = std::isnan(lo) ? v : std::min(lo, v);
        hi = std::isnan(hi) ? v : std::max(hi, v);
      }
      out += "," + (count ? num(sum / count) : std::string()) + "," + num(lo) + "," + num(hi);
    }
    out += "\n";
  }
  return out;
}

}  // namespace squama
