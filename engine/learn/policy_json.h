// A trained policy as JSON, in the deploy runner's format "squama-policy-1"
// (engine/deploy/policy_file.h): observation normalization, the actor's
// layers (W row-major, tanh | linear), the action scaling. squama adds keys
// the runner ignores: "log_std" (the Gaussian's state-independent log-std),
// "critic" (its layers), "observation.count" (the normalizer's sample count)
// and "observation_layout" (block names and sizes).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/learn/actor_critic.h"
#include "engine/learn/running_stats.h"

namespace squama {

struct ActionScaling {
  std::vector<double> scale, offset;  // q_ref = offset + scale * clip(a, -1, 1)
};

struct Policy {
  ActorCritic ac;  // the critic is zero when the file has none
  ObsNormalizer obs_norm;
  ActionScaling action;
};

nlohmann::json policy_json(const ActorCritic& ac, const ObsNormalizer& obs_norm,
                           const ActionScaling& action, const nlohmann::json& observation_layout);

// Reads what policy_json writes (the critic and log_std are optional: a
// policy from elsewhere then acts deterministically). Throws UserError naming
// `file` and the field for a wrong format or inconsistent layer sizes.
Policy read_policy_json(const std::string& file, const nlohmann::json& doc);
Policy load_policy(const std::string& file);

// Action scaling to the joint limits: offset = midpoint, scale = half range.
ActionScaling joint_limit_scaling(const std::vector<double>& lower,
                                  const std::vector<double>& upper);

}  // namespace squama
