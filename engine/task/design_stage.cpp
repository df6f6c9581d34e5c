#include "engine/task/design_stage.h"

#include <algorithm>
#include <cmath>

#include "engine/util/angles.h"
#include "engine/util/user_error.h"

namespace squama {

DesignStageEnvironment::DesignStageEnvironment(std::unique_ptr<Environment> inner, std::vector<int> free,
                                               std::vector<double> start)
    : inner_(std::move(inner)), free_(std::move(free)), start_(std::move(start)), design_(start_) {
  if (!inner_->set_design(start_)) throw UserError("a design stage needs a task whose design can change per episode");
}

int DesignStageEnvironment::action_size() const {
  return std::max(inner_->action_size(), static_cast<int>(free_.size()));
}

std::vector<double> DesignStageEnvironment::design_of(const double* action) const {
  std::vector<double> d = start_;
  for (size_t k = 0; k < free_.size(); ++k) {
    const size_t i = static_cast<size_t>(free_[k]);
    d[i] = wrap_two_pi(start_[i] + kPi * std::clamp(action[k], -1.0, 1.0));
  }
  return d;
}

void DesignStageEnvironment::reset(Rng& rng) {
  stage_ = true;
  design_ = start_;
  inner_->set_design(start_);
  inner_->reset(rng);
}

void DesignStageEnvironment::observe(double* obs) const {
  obs[0] = stage_ ? 1.0 : 0.0;
  inner_->observe(obs + 1);
  if (stage_)  // only the (start) design is seen: no target, no state
    std::fill(obs + 1 + inner_->design_inputs(), obs + observation_size(), 0.0);
}

StepResult DesignStageEnvironment::step(const double* action, Rng& rng) {
  if (!stage_) return inner_->step(action, rng);
  design_ = design_of(action);
  inner_->set_design(design_);
  inner_->reset(rng);  // the task starts on the chosen design
  stage_ = false;
  return StepResult{};
}

}  // namespace squama
