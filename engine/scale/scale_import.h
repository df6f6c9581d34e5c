// Importing pull-test measurements into a scale file (`squama scales import`).
// Input CSV (one row per trial; '#' comment and blank lines skipped; no quoting):
//   direction_deg,normal_load_n,friction_force_n,trial
// direction_deg: sliding direction in the scale frame (any finite value, wrapped to
// [0, 360)); normal_load_n > 0 and friction_force_n > 0 (magnitudes, N); trial: a
// non-empty label, unique per direction. Columns may come in any order; extra
// columns (notes, speed, ...) are ignored. Per direction mu = friction / normal per
// trial; mu is the mean, mu_std the sample standard deviation (n - 1) over >= 2 trials.
// The directions must cover the circle: >= 3 distinct, no gap > 135 deg. The 8
// profile points (0, 45, ..., 315 deg) take the measurement at that direction, or
// linear interpolation on the circle between the two neighbouring directions.
#pragma once

#include <string>
#include <vector>

#include "engine/friction/friction_polygon.h"

namespace squama {

struct DirectionStats {
  double direction_deg = 0.0;  // in [0, 360)
  double mu = 0.0;             // mean over trials
  double mu_std = 0.0;         // sample standard deviation
  int trials = 0;
};

// Sorted by direction. Throws one UserError listing every bad row as file:line.
std::vector<DirectionStats> read_measurements(const std::string& csv_file);

// Periodic linear interpolation of the mean (or std) at 0, 45, ..., 315 deg.
FrictionProfile profile_from_measurements(const std::vector<DirectionStats>& d, bool use_std);

struct ScaleImport {
  std::string id;
  std::string description;        // empty: generated
  std::string measurements;       // the path written into the scale file
  double footprint_length_mm = 10.0;
  double footprint_width_mm = 10.0;
  std::string mesh;               // the printed part that was measured (empty: none given)
  std::string material;           // what it was printed in (empty: not given)
};

// The scale TOML (format: scales/README.md) with provenance "measured".
std::string measured_scale_toml(const ScaleImport& import, const std::vector<DirectionStats>& d);

}  // namespace squama
