// Robustness of a frozen-control design to manufacturing error (paper Sec.
// 8.2: scales mounted up to 10 deg off): every link's orientation perturbed
// independently and uniformly within +-perturb, the project's gait run from
// its initial state, the rotation and the [task] objective recorded. Trial k
// draws from stream (seed, k), so results do not depend on the worker count.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama {

struct RobustnessOptions {
  double perturb = 0.0;  // rad, the half-width of the uniform error per link
  int trials = 100;
  std::uint64_t seed = 0;
  int workers = 1;
};

struct RobustnessTrial {
  std::vector<double> orientation;  // rad
  double rotation_deg = 0.0;        // |heading change| over simulation.duration, unwrapped
  double score = 0.0;               // the [task] objective
  bool diverged = false;
};

struct RobustnessResult {
  RobustnessTrial nominal;
  std::vector<RobustnessTrial> trials;
  // Over the trials that did not diverge.
  double mean_rotation_deg = 0.0, min_rotation_deg = 0.0, max_rotation_deg = 0.0,
         std_rotation_deg = 0.0;
  double mean_score = 0.0, min_score = 0.0;
  int diverged = 0;
};

// Throws UserError naming the project file when its task is not open_loop.
RobustnessResult evaluate_robustness(const Project& project, const ScaleLibrary& scales,
                                     const std::vector<double>& design,
                                     const RobustnessOptions& options);

// robustness.json: nominal_rotation_deg, mean/min/max/std_rotation_deg, trials,
// the objective's nominal and mean, the perturbation and seed.
nlohmann::json robustness_json(const Project& project, const RobustnessResult& result,
                               const RobustnessOptions& options);
// trials.csv: trial, <link>_deg..., rotation_deg, <objective>, diverged.
std::string robustness_trials_csv(const Project& project, const RobustnessResult& result);

}  // namespace squama
