// A control task over a simulated robot, as reinforcement learning sees it:
// reset, observe, step (reward, done). One Environment per rollout slot; it
// owns its per-worker state (e.g. a Simulator on a shared SimModel) and draws
// randomness only from the Rng it is handed. What it reports about an
// episode is task-generic (task_metrics.h): its own sums, and a summary of
// named metrics over episodes.
#pragma once

#include <vector>

#include "engine/task/task_metrics.h"
#include "engine/util/rng.h"

namespace squama {

struct StepResult {
  double reward = 0.0;
  bool terminated = false;  // a true end (e.g. the simulation diverged): no bootstrap
  bool truncated = false;   // the episode's time limit
  bool done() const { return terminated || truncated; }
};

class Environment {
 public:
  virtual ~Environment() = default;
  virtual int observation_size() const = 0;
  virtual int action_size() const = 0;
  // Control period [s] (one step).
  virtual double control_period() const = 0;
  // Body length [m], for speeds in body lengths per second.
  virtual double body_length() const = 0;
  // How many leading observation entries describe the design (e.g. cos d_i,
  // sin d_i): inputs in [-1, 1] that a learner scales by a fixed rule, never
  // by running statistics (ObsNormalizer::fixed).
  virtual int design_inputs() const { return 0; }

  // The design (scale orientation [rad] per link) of the episodes started by
  // later reset() calls. Returns false when this environment's design is
  // fixed at construction (the default).
  virtual bool set_design(const std::vector<double>& /*orientation*/) { return false; }

  // Starts an episode (new targets drawn from rng).
  virtual void reset(Rng& rng) = 0;
  // The observation of the current state, observation_size() values.
  virtual void observe(double* obs) const = 0;
  // Applies an action (action_size() values, clipped to [-1, 1]) for one
  // control period.
  virtual StepResult step(const double* action, Rng& rng) = 0;
  // The current (or last) episode's metrics.
  virtual EpisodeMetrics metrics() const = 0;
  // Episodes of this task (metrics() of each, and their returns) as named
  // metrics: the same names, in the same order, for any set of episodes.
  virtual TaskSummary summarize(const std::vector<EpisodeMetrics>& episodes,
                                const std::vector<double>& returns) const = 0;
};

}  // namespace squama
