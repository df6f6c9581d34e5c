// A trained closed-loop policy as run.py evaluates it (format "squama-policy-1"):
//   {"format": "squama-policy-1",
//    "observation": {"mean": [N], "var": [N], "clip": 10.0, "epsilon": 1e-8, "fixed": [N]},
//    "layers": [{"weights": [[in] x out], "bias": [out], "activation": "tanh"|"linear"}, ...],
//    "action": {"scale": [J], "offset": [J], "clip": 1.0}}
// obs_n = clip((obs - mean) / sqrt(var + epsilon), -clip, clip), except obs_n = obs
// where the optional "fixed" (0/1 per entry) is 1 (the design inputs); each layer computes
// act(W x + b) with W stored row-major (one row per output, like torch.nn.Linear);
// the joint reference is q_ref[j] = offset[j] + scale[j] * clip(a[j], -clip, clip) [rad],
// then clamped to the joint limits. N = observation_size(project) (task/observation_layout.h),
// J = number of joints. The deterministic actor mean is used (no sampling).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace squama {

struct PolicyFile {
  std::string content;       // the file as read, copied into the bundle
  nlohmann::json summary;    // for the manifest: layer sizes and activations
};

// Throws UserError naming the file and the offending field (with its index)
// for bad JSON, a wrong format tag, inconsistent sizes or non-finite numbers.
PolicyFile read_policy_file(const std::string& file, int observation_size, int action_size);

}  // namespace squama
