// A control task over a simulated robot, as reinforcement learning sees it:
// reset, observe, step (reward, done). One Environment per rollout slot; it
// owns its per-worker state (e.g. a Simulator on a shared SimModel) and draws
// randomness only from the Rng it is handed.
//
// Navigation metrics (every task here reaches targets): an episode ends with
// one target pending unless it ended on an arrival.
#pragma once

#include <vector>

#include "engine/util/rng.h"

namespace squama {

struct StepResult {
  double reward = 0.0;
  bool terminated = false;  // a true end (e.g. the simulation diverged): no bootstrap
  bool truncated = false;   // the episode's time limit
  bool done() const { return terminated || truncated; }
};

struct NavMetrics {
  int targets_reached = 0;
  double completed_distance = 0.0;  // m, start-to-target distances of reached targets
  double completed_time = 0.0;      // s, time spent on reached targets
  double seconds = 0.0;             // s, episode length so far
  bool diverged = false;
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
  virtual const NavMetrics& metrics() const = 0;
};

}  // namespace squama
