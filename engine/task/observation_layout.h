// The policy's observation, block by block, as PointNavigation::observe
// writes it and run.py rebuilds it from the bundle's manifest:
//   cos d_i, sin d_i (links) | q_j [rad] | qdot_j [rad/s] | target in the head frame [m] (2)
// The target block exists for point navigation only; delivery has, instead,
//   object in the head frame [m] (2) | object heading in the head frame: cos, sin (2) |
//   zone in the head frame [m] (2)
// and ski (ski.h): target in the head frame [m] (2) | head velocity in the
// head frame [m/s] (2) | the terrain normal in the head frame, x and y (2)
#pragma once

#include <nlohmann/json.hpp>

#include "engine/model/project.h"

namespace squama {

// [{"name", "size"}, ...] in observation order.
nlohmann::json observation_layout(const Project& project);
int observation_size(const Project& project);

}  // namespace squama
