// The dense-grid reference of a frozen-control design problem (paper Sec.
// 8.2, Fig. 9): every combination of the free links' orientations on a grid
// of `step` (0, step, 2 step, ... below 360 deg), scored by the [task]
// objective; frozen links keep the project's orientation. Designs are scored
// in index order, `workers` at a time (a score is a function of the design
// alone, so the result does not depend on the worker count), and DIR/grid.csv
// is rewritten atomically after every chunk: a killed grid resumes from the
// rows it holds.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/design/design_objective.h"
#include "engine/model/project.h"

namespace squama {

struct GridOptions {
  double step = 0.0;  // rad; 360 deg must be a whole number of steps
  int workers = 1;
  std::string out_dir;
  bool resume = false;
  std::function<void(const std::string&)> progress;  // one line per chunk
  long stop_after = 0;  // > 0: stop after this many designs of this call (tests)
};

struct GridResult {
  std::vector<std::vector<double>> designs;  // rad, every link, in index order
  std::vector<double> scores;                // NaN: the simulation diverged
  long best = -1;                            // index of the highest score
  bool finished = false;
};

// The grid's designs in index order: the last free link varies fastest.
std::vector<std::vector<double>> grid_designs(const Project& project, double step);

// Throws UserError for a step that does not divide 360 deg or a grid beyond
// 10^6 designs, and (resume) for a grid.csv of another grid.
GridResult run_grid(const Project& project, const ObjectiveFactory& objective,
                    const GridOptions& options);

}  // namespace squama
