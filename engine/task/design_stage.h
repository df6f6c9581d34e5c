// Joint design and control in one episode, BodyGen / Transform2Act style
// (the paper's BodyGen-MLP baseline, Sec. 7): every episode opens with a
// design stage of one control step in which the policy's action sets the free
// links' scale orientations, d_i = start_i + pi a_i (a in [-1, 1]: the whole
// circle, a = 0 the project's design); the inner task then starts on that
// design and runs as usual. One PPO covers the whole episode.
//
// Observation: [stage (1 in the design stage, 0 after), the inner task's
// observation]. In the design stage the inner observation shows the design
// inputs of the start design and zeros elsewhere, so the design chosen does
// not depend on the episode's targets: the deterministic policy picks one
// design. Actions: max(inner actions, free links) entries; the design stage
// reads the first `free links`, the task the first `inner actions`.
// The design step earns no reward and counts as one control step.
#pragma once

#include <memory>
#include <vector>

#include "engine/task/environment.h"

namespace squama {

class DesignStageEnvironment final : public Environment {
 public:
  // `inner` must accept set_design(); `free`: indices of the links the
  // design stage sets; `start`: the design [rad] of every link.
  DesignStageEnvironment(std::unique_ptr<Environment> inner, std::vector<int> free, std::vector<double> start);

  int observation_size() const override { return 1 + inner_->observation_size(); }
  int action_size() const override;
  double control_period() const override { return inner_->control_period(); }
  double body_length() const override { return inner_->body_length(); }
  int design_inputs() const override { return 1 + inner_->design_inputs(); }
  void reset(Rng& rng) override;
  void observe(double* obs) const override;
  StepResult step(const double* action, Rng& rng) override;
  EpisodeMetrics metrics() const override { return inner_->metrics(); }
  TaskSummary summarize(const std::vector<EpisodeMetrics>& episodes, const std::vector<double>& returns) const override {
    return inner_->summarize(episodes, returns);
  }

  // The design of the current (or last) episode [rad, every link].
  const std::vector<double>& design() const { return design_; }
  // The design an action of the design stage chooses.
  std::vector<double> design_of(const double* action) const;

 private:
  std::unique_ptr<Environment> inner_;
  std::vector<int> free_;
  std::vector<double> start_, design_;
  bool stage_ = true;
};

}  // namespace squama
