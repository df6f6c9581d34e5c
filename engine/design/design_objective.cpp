#include "engine/design/design_objective.h"

#include <cmath>

#include "engine/sim/simulator.h"
#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

class OpenLoopObjective final : public DesignObjective {
 public:
  OpenLoopObjective(const Project& p, const ScaleLibrary& scales)
      : model_(std::make_shared<SimModel>(p, scales)), sim_(*model_) {}

  std::optional<double> score(const std::vector<double>& orientation) override {
    const Project& p = model_->project();
    sim_.reset(orientation);  // every evaluation starts from the project's initial state
    try {
      return objective_score(p, run_open_loop(sim_, p.sim.duration, 0.0).summary);
    } catch (const SimulationDiverged&) {
    }
    return std::nullopt;
  }

 private:
  std::shared_ptr<const SimModel> model_;
  Simulator sim_;
};

}  // namespace

double objective_score(const Project& p, const RunSummary& s) {
  switch (p.task.objective) {
    case Objective::forward_distance: return s.forward_distance;
    case Objective::turning: return -s.heading_dot;
    case Objective::rotation: return rad_to_deg(std::abs(s.heading_change));
    case Objective::displacement: {
      const Vec2 d = s.final_com - s.initial_com;
      return d.x * std::cos(p.task.direction) + d.y * std::sin(p.task.direction);
    }
  }
  return s.forward_distance;
}

ObjectiveFactory open_loop_objective(const Project& p, const ScaleLibrary& scales) {
  if (p.task.type != TaskType::open_loop)
    throw UserError(p.source_file + ": [task] type: design search with a frozen controller needs \"open_loop\" (got \"" +
                    task_type_name(p.task.type) + "\")");
  return [p, &scales] { return std::make_unique<OpenLoopObjective>(p, scales); };
}

std::string objective_label(const Project& p) {
  switch (p.task.objective) {
    case Objective::forward_distance: return "forward_distance_m";
    case Objective::turning: return "turning_neg_cos";
    case Objective::rotation: return "rotation_deg";
    case Objective::displacement: return "displacement_m";
  }
  return "score";
}

long control_steps_per_evaluation(const Project& p) {
  return std::lround(p.sim.duration * p.sim.control_rate);
}

}  // namespace squama
