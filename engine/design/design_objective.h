// What a design search maximizes: the score of a full design (one scale
// orientation per link, radians). One objective per worker: each owns its
// simulator state (DESIGN.md: the model shared, the state per worker).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama {

class DesignObjective {
 public:
  virtual ~DesignObjective() = default;
  // nullopt when the simulation diverged.
  virtual std::optional<double> score(const std::vector<double>& orientation) = 0;
};

using ObjectiveFactory = std::function<std::unique_ptr<DesignObjective>()>;

struct RunSummary;

// Frozen control (paper Sec. 8.2 "Turning"): the project's open-loop gait for
// simulation.duration from the project's initial state (Simulator::reset:
// a score is a function of the design alone), scored by [task] objective:
//   forward_distance  COM displacement along the initial heading [m]
//   turning           -cos(heading change): 1 for a half turn, -1 for none
//                     (the paper's dot-product objective; it cannot tell a
//                     half turn from one and a half)
//   rotation          |heading change| [deg], unwrapped: total turning
//   displacement      COM displacement along direction_deg [m]
// Throws UserError naming the project file when its task is not open_loop.
ObjectiveFactory open_loop_objective(const Project& project, const ScaleLibrary& scales);

// The [task] objective of a finished open-loop run (what score() returns;
// `squama simulate` writes it into summary.json).
double objective_score(const Project& project, const RunSummary& summary);

// The objective's name and unit for tables ("turning", "-cos(heading change)").
std::string objective_label(const Project& project);

// Control steps one evaluation simulates (duration x control_rate).
long control_steps_per_evaluation(const Project& project);

}  // namespace squama
