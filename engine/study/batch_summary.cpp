#include "engine/study/batch_summary.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/io/csv_table.h"
#include "engine/util/atomic_file.h"
#include "engine/util/statistics.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json json_or_null(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return nullptr;
  try {
    return nlohmann::json::parse(read_file(file));
  } catch (const std::exception&) {
    return nullptr;
  }
}

double number_or_nan(const nlohmann::json& j, const std::string& key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNaN;
}

std::string cell(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string();
}

// Finished runs' final metrics for one project and method, in seed order.
std::vector<double> finals(const std::vector<RunResult>& results, const std::string& project,
                           const std::string& method) {
  std::vector<double> v;
  for (const RunResult& r : results)
    if (r.finished && r.run->project == project && r.run->method == method &&
        std::isfinite(r.metric))
      v.push_back(r.metric);
  return v;
}

std::string steps_text(long long s) {
  if (s >= 1'000'000) return fmt::format("{:.2f} M", s / 1e6);
  if (s >= 10'000) return fmt::format("{:.0f} k", s / 1e3);
  return std::to_string(s);
}

std::string project_name(const std::vector<RunResult>& results, const std::string& project) {
  for (const RunResult& r : results)
    if (r.run->project == project) return r.run->project_name;
  return project;
}

std::string p_text(double p) {
  return p < 0.001 ? "< 0.001" : fmt::format("{:.3f}", p);
}

}  // namespace

std::vector<RunResult> collect_results(const Sweep& s, const std::vector<BatchRun>& runs,
                                       bool curves) {
  std::vector<RunResult> out;
  for (const BatchRun& b : runs) {
    RunResult r;
    r.run = &b;
    r.metric = kNaN;
    const fs::path dir(b.dir);
    const nlohmann::json manifest = json_or_null(dir / "run.json");
    if (manifest.is_object()) {
      r.finished = manifest.value("finished", false);
      r.control_steps = manifest.value("control_steps", 0LL);
      r.eval_control_steps = std::max(0LL, manifest.value("eval_control_steps", 0LL));
      r.wall_seconds = manifest.value("wall_seconds", 0.0);
    }
    const nlohmann::json final =
        json_or_null(dir / (s.command == "codesign" ? "eval.json" : "best_design.json"));
    r.metric = number_or_nan(final, s.metric);
    if (!final.is_object()) r.finished = false;
    std::error_code ec;
    if (curves && fs::is_regular_file(dir / "design_history.csv", ec)) {
      try {
        const CsvTable t = read_csv((dir / "design_history.csv").string());
        const int steps = t.column("control_steps"), y = t.column(s.curve);
        if (steps >= 0 && y >= 0)
          for (const auto& row : t.rows) {
            r.curve_steps.push_back(std::isfinite(row[steps]) ? static_cast<long long>(row[steps])
                                                              : 0);
            r.curve.push_back(row[y]);
          }
      } catch (const std::exception&) {
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

MeanCurve mean_curve(const std::vector<RunResult>& results, const std::string& project,
                     const std::string& method) {
  MeanCurve c;
  std::vector<const RunResult*> seeds;
  for (const RunResult& r : results)
    if (r.finished && r.run->project == project && r.run->method == method) seeds.push_back(&r);
  size_t rounds = 0;
  for (const RunResult* r : seeds) rounds = std::max(rounds, r->curve.size());
  for (size_t k = 0; k < rounds; ++k) {
    std::vector<double> v;
    long long steps = 0;
    for (const RunResult* r : seeds)
      if (k < r->curve.size() && std::isfinite(r->curve[k])) {
        v.push_back(r->curve[k]);
        steps = std::max(steps,
                         r->curve_steps[k]);  // the same in every seed: the budget is deterministic
      }
    if (v.empty()) continue;
    c.steps.push_back(steps);
    c.mean.push_back(mean_of(v));
    c.std.push_back(sample_std(v));
    c.n.push_back(static_cast<int>(v.size()));
  }
  return c;
}

std::string summary_csv(const Sweep& s, const std::vector<RunResult>& results) {
  std::string out = fmt::format(
      "project,method,seed,finished,{},control_steps,eval_control_steps,wall_seconds,dir\n",
      s.metric);
  for (const RunResult& r : results)
    out += fmt::format("{},{},{},{},{},{},{},{:.1f},{}\n", r.run->project_name, r.run->method,
                       r.run->seed, r.finished ? 1 : 0, cell(r.metric), r.control_steps,
                       r.eval_control_steps, r.wall_seconds, r.run->dir);
  return out;
}

std::string summary_markdown(const Sweep& s, const std::vector<RunResult>& results) {
  std::string out =
      fmt::format("# Batch {}: {} runs of `squama {}`\n\n", s.name, results.size(), s.command);
  int finished = 0;
  for (const RunResult& r : results) finished += r.finished ? 1 : 0;
  out += fmt::format(
      "Final metric `{}` (higher is better); curve `{}` against control steps. {} of {} runs "
      "finished.\n",
      s.metric, s.curve, finished, results.size());
  for (const std::string& project : s.projects) {
    double best = -std::numeric_limits<double>::infinity();
    std::string best_method;
    for (const std::string& m : s.methods) {
      const std::vector<double> v = finals(results, project, m);
      if (!v.empty() && mean_of(v) > best) best = mean_of(v), best_method = m;
    }
    // A fraction of the best is a target only for a positive best (a rotation, a speed).
    const double target = best > 0 ? s.fraction_of_best * best : kNaN;
    out += fmt::format("\n## {}\n\n", project_name(results, project));
    out += fmt::format(
        "| method | runs | {} (mean ± std) | min | max | control steps per run | control steps "
        "until "
        "the mean `{}` reaches {:.0f}% of the best mean final {} |\n",
        s.metric, s.curve, 100 * s.fraction_of_best, s.metric);
    out += "| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const std::string& m : s.methods) {
      const std::vector<double> v = finals(results, project, m);
      long long budget = 0;
      for (const RunResult& r : results)
        if (r.finished && r.run->project == project && r.run->method == m)
          budget = std::max(budget, r.control_steps);
      std::string reach = std::isfinite(target) ? "not reached" : "n/a (best mean <= 0)";
      if (std::isfinite(target)) {
        const MeanCurve c = mean_curve(results, project, m);
        for (size_t k = 0; k < c.mean.size(); ++k)
          if (c.mean[k] >= target) {
            reach = steps_text(c.steps[k]);
            break;
          }
      }
      if (v.empty()) {
        out += fmt::format("| {} | 0 | | | | | |\n", m);
        continue;
      }
      out += fmt::format("| {}{} | {} | {:.4g} ± {:.3g} | {:.4g} | {:.4g} | {} | {} |\n", m,
                         m == best_method && best > 0 ? " (best)" : "", v.size(), mean_of(v),
                         sample_std(v), *std::min_element(v.begin(), v.end()),
                         *std::max_element(v.begin(), v.end()), steps_text(budget), reach);
    }
  }
  return out;
}

std::string curves_csv(const Sweep& s, const std::vector<RunResult>& results) {
  std::string out =
      fmt::format("project,method,round,control_steps,{0}_mean,{0}_std,seeds\n", s.curve);
  for (const std::string& project : s.projects)
    for (const std::string& m : s.methods) {
      const MeanCurve c = mean_curve(results, project, m);
      for (size_t k = 0; k < c.mean.size(); ++k)
        out += fmt::format("{},{},{},{},{},{},{}\n", project_name(results, project), m, k,
                           c.steps[k], cell(c.mean[k]), cell(c.std[k]), c.n[k]);
    }
  return out;
}

std::string significance_markdown(const Sweep& s, const std::vector<RunResult>& results) {
  std::string out =
      fmt::format("# Batch {}: `{}` against every other method\n\n", s.name, s.default_method);
  out += fmt::format(
      "Final `{}` per run; two-sided tests. Welch's t-test does not assume equal variances; "
      "Hedges' g is the "
      "mean difference over the pooled standard deviation, corrected for small samples. The "
      "Mann-Whitney U test "
      "is exact (every assignment of the pooled values to the two groups); its rank-biserial r is "
      "+1 when every "
      "run of `{}` beats every run of the other method. **With n runs per method the exact test "
      "cannot give a "
      "p-value below its floor (0.1 for 3 against 3):** at these sample sizes a large effect is "
      "evidence, a "
      "p-value above 0.05 is not evidence of no difference, and nothing here is corrected for "
      "multiple "
      "comparisons.\n",
      s.metric, s.default_method);
  for (const std::string& project : s.projects) {
    out += fmt::format("\n## {}\n\n", project_name(results, project));
    out +=
        "| method | n | mean | default − method | Welch t | df | p (Welch) | Hedges g | U | p "
        "(exact U) | p floor | "
        "rank-biserial r |\n";
    out += "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    const std::vector<double> a = finals(results, project, s.default_method);
    out += fmt::format("| {} (default) | {} | {} | | | | | | | | | |\n", s.default_method, a.size(),
                       a.empty() ? "" : fmt::format("{:.4g}", mean_of(a)));
    for (const std::string& m : s.methods) {
      if (m == s.default_method) continue;
      const std::vector<double> b = finals(results, project, m);
      std::string row = fmt::format("| {} | {} | {} | ", m, b.size(),
                                    b.empty() ? "" : fmt::format("{:.4g}", mean_of(b)));
      if (a.empty() || b.empty()) {
        out += row + "| | | | | | | | |\n";
        continue;
      }
      row += fmt::format("{:+.4g} | ", mean_of(a) - mean_of(b));
      const WelchTest w = welch_t_test(a, b);
      row += w.defined ? fmt::format("{:.3g} | {:.3g} | {} | {:.3g} | ", w.t, w.df, p_text(w.p),
                                     w.hedges_g)
                       : "n/a | | | | ";
      const MannWhitneyTest u = mann_whitney_u(a, b);
      row += fmt::format("{:g} | {} | {} | {:+.2f} |\n", u.u, p_text(u.p), p_text(u.min_p),
                         u.rank_biserial);
      out += row;
    }
  }
  return out;
}

void write_batch_summary(const Sweep& s, const std::vector<RunResult>& results,
                         const std::string& out_dir) {
  const fs::path dir(out_dir);
  write_file_atomic(dir / "summary.csv", summary_csv(s, results));
  write_file_atomic(dir / "summary.md", summary_markdown(s, results));
  write_file_atomic(dir / "curves.csv", curves_csv(s, results));
  write_file_atomic(dir / "significance.md", significance_markdown(s, results));
}

}  // namespace squama
