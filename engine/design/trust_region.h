// The trust region of TuRBO-1 (Eriksson et al. 2019) on the torus of scale
// orientations, as DESIGN.md "Co-design" states it: a box centred at the best
// design, side length in normalized units (1 = a full turn, 2 pi) scaled per
// dimension by the GP's lengthscales; doubled after success_tolerance
// consecutive improving rounds (up to length_max), halved after
// failure_tolerance consecutive failures; below length_min the search restarts.
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <vector>

#include "engine/learn/rng.h"
#include "engine/model/project.h"

namespace squama {

struct TrustRegionState {
  double length = 0.8;
  int successes = 0;
  int failures = 0;
  double best = -std::numeric_limits<double>::infinity();  // best score since the last restart
};

// max(4, dims) when the setting is 0.
int failure_tolerance(const TrustRegionSettings& settings, int dims);

// A round improved when its best score beats the region's best by 1e-3 |best|.
// Returns true when the region has shrunk below length_min (restart).
bool update_trust_region(TrustRegionState& state, const TrustRegionSettings& settings, int dims,
                         double round_best);

// Per-dimension side lengths (normalized units) of a region of `length`:
// TuRBO's weights l_i / geometric mean(l), each side capped at one full turn.
std::vector<double> region_sides(double length, const std::vector<double>& lengthscales);

// `count` candidates uniform in the box centred at `centre` (radians), each
// coordinate wrapped to [0, 2 pi). One row per candidate.
Eigen::MatrixXd region_candidates(const std::vector<double>& centre, const std::vector<double>& sides, int count,
                                  Rng& rng);

// `count` points of a Latin hypercube over [0, 2 pi)^dims, one per row.
Eigen::MatrixXd latin_hypercube(int count, int dims, Rng& rng);

}  // namespace squama
