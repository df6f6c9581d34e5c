// A training checkpoint (format "squama-checkpoint-2"), taken between
// iterations: every parameter, Adam's moments and step count, both
// normalizers, every random stream (minibatch shuffles, each environment's
// task and noise streams), the iteration and step counters, the learning
// curve so far and the configuration it belongs to. Doubles are written with
// round-trip precision, so a resumed run continues bit for bit.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/io/json_reader.h"
#include "engine/learn/ppo_update.h"

namespace squama {

// One iteration of a learning curve: the rollout's completed episodes,
// summarized by the task (its metrics, the same names every row).
struct CurveRow {
  int iteration = 0;
  long long control_steps = 0;
  double mean_return = 0;
  std::vector<Metric> metrics;
  int episodes = 0;
  double wall_seconds = 0;
};

// curves.csv: iteration, control_steps, mean_return, <the task's metrics>,
// episodes, wall_seconds.
std::string curves_csv(const std::vector<CurveRow>& rows);

nlohmann::json checkpoint_json(const PpoConfig& cfg, const PpoState& state,
                               const std::vector<EnvSlot>& slots,
                               const std::vector<CurveRow>& curves, double wall_seconds);
// Restores into state/slots/curves (shaped for the same problem). Throws
// UserError naming `file` and the field when the checkpoint belongs to a
// different configuration (seed, environments, steps, network sizes).
void restore_checkpoint(const JsonReader& doc, const PpoConfig& cfg, PpoState& state, std::vector<EnvSlot>& slots,
                        std::vector<CurveRow>& curves, double& wall_seconds);

}  // namespace squama
