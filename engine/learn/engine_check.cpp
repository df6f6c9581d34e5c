#include "engine/learn/engine_check.h"

#include <fmt/format.h>

#include <cmath>

#include "engine/task/task_metrics.h"

namespace squama {

EngineCheck engine_check(const Evaluation& run, const std::string& engine,
                         const Evaluation& reference, const std::string& reference_engine) {
  EngineCheck c;
  c.engine = engine;
  c.reference_engine = reference_engine;
  const double se = run.return_standard_error(), se_ref = reference.return_standard_error();
  c.return_gap = reference.summary.mean_return - run.summary.mean_return;
  c.allowed_gap = 2.0 * std::sqrt(se * se + se_ref * se_ref);
  c.agree = std::abs(c.return_gap) <= c.allowed_gap + 1e-12 * std::abs(run.summary.mean_return);
  c.json = {{"engine", engine},
            {"reference_engine", reference_engine},
            {"mean_return", run.summary.mean_return},
            {"return_standard_error", se},
            {"reference_mean_return", reference.summary.mean_return},
            {"reference_return_standard_error", se_ref},
            {"return_gap", c.return_gap},
            {"allowed_gap", c.allowed_gap},
            {"agree", c.agree},
            {"reference", task_summary_json(reference.summary)}};
  return c;
}

std::string engine_check_warning(const EngineCheck& c) {
  if (c.agree) return "";
  return fmt::format(
      "warning: the final policy returns {:.4f} on {} and {:.4f} on {}: a gap of {:.4f}, beyond "
      "the seed "
      "spread ({:.4f}); the engines disagree on this run (eval.json: engine_check)",
      c.json["mean_return"].get<double>(), c.engine, c.json["reference_mean_return"].get<double>(),
      c.reference_engine, c.return_gap, c.allowed_gap);
}

}  // namespace squama
