// The engine cross-check of a run's final evaluation: the same policy, the
// same episodes (same seed), once on the engine that trained it (the planar
// kernel) and once on Simbody, the engine of record. They agree when their
// mean returns differ by at most two standard errors of the difference (the
// seed spread of a score); eval.json and run.json record both.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "engine/learn/evaluate.h"

namespace squama {

struct EngineCheck {
  std::string engine, reference_engine;  // e.g. "planar_kernel", "simbody"
  double return_gap = 0.0;               // reference mean return - run's
  double allowed_gap = 0.0;              // 2 sqrt(SE^2 + SE_ref^2)
  bool agree = true;
  nlohmann::json json;  // eval.json's "engine_check"
};

EngineCheck engine_check(const Evaluation& run, const std::string& engine,
                         const Evaluation& reference, const std::string& reference_engine);

// The warning a run prints when the engines disagree ("" when they agree).
std::string engine_check_warning(const EngineCheck& check);

}  // namespace squama
