// The trust region of TuRBO-1 (Eriksson et al. 2019) on the torus of scale
// orientations, as DESIGN.md "Co-design" and paper Sec. 5 state it: a box
// centred at the best design observed, its side [rad] scaled per dimension by
// the GP's lengthscales and never longer than side_max (nor a full turn);
// doubled after success_tolerance consecutive improving rounds (up to
// side_max), halved after failure_tolerance consecutive failures; below
// side_min the search restarts.
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <vector>

#include "engine/util/rng.h"
#include "engine/model/project.h"

namespace squama {

struct TrustRegionState {
  double length = 0.8 * 2.0 * 3.14159265358979323846;  // side [rad] before per-dimension scaling
  int successes = 0;
  int failures = 0;
  double best = -std::numeric_limits<double>::infinity();  // best score since the last restart
};

// `squama design` (frozen control, cheap evaluations: a wide search):
// initial side 288 deg (TuRBO's 0.8 of the domain), minimum 2.8125 deg
// (2^-7 of a turn), maximum 576 deg (1.6; each side still at most a turn).
TrustRegionSettings search_region_defaults();
// `squama codesign` (paper Alg. 2: one controller shared by the designs in
// the region, so steps stay small): initial side 30 deg, minimum 2.8125 deg,
// maximum 90 deg (a proposal within 45 deg of the centre).
TrustRegionSettings codesign_region_defaults();
// `given` with its unset (0) sides taken from `defaults`; the default bounds
// widen to include a given initial side.
TrustRegionSettings with_defaults(const TrustRegionSettings& given, const TrustRegionSettings& defaults);

// max(4, dims) when the setting is 0.
int failure_tolerance(const TrustRegionSettings& settings, int dims);

// A round improved when its best score beats the region's best by 1e-3 |best|.
// Returns true when the region has shrunk below side_min (restart).
bool update_trust_region(TrustRegionState& state, const TrustRegionSettings& settings, int dims,
                         double round_best);

// Per-dimension sides [rad] of a region of side `length`: TuRBO's weights
// l_i / geometric mean(l), each side capped at `side_max` and at a full turn.
std::vector<double> region_sides(double length, const std::vector<double>& lengthscales, double side_max);

// `count` candidates uniform in the box centred at `centre` with `sides`
// (radians), each coordinate wrapped to [0, 2 pi). One row per candidate.
Eigen::MatrixXd region_candidates(const std::vector<double>& centre, const std::vector<double>& sides, int count,
                                  Rng& rng);

// `count` points of a Latin hypercube over [0, 2 pi)^dims, one per row.
Eigen::MatrixXd latin_hypercube(int count, int dims, Rng& rng);

}  // namespace squama
