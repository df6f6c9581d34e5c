// Point-navigation metrics over episodes (the paper's Fig. 6 metric is the
// speed): success rate = targets reached / targets attempted, where every
// episode attempts its reached targets plus the one pending at its end;
// speed = completed start-to-target distance / time spent on completed targets
// (the paper's metric; it only sees completed targets, so a policy that
// reaches few targets by chance can still score a high speed); net speed =
// completed distance / all episode time, which counts the time spent failing.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "engine/task/environment.h"

namespace squama {

struct NavSummary {
  int episodes = 0;
  int targets_reached = 0;
  int diverged = 0;
  double mean_return = 0.0;
  double success_rate = 0.0;
  double speed = 0.0;               // m/s over completed targets (0 when none)
  double speed_body_lengths = 0.0;  // body lengths per second
  double targets_per_episode = 0.0;
  double net_speed = 0.0;  // m/s over all episode time
};

NavSummary summarize_navigation(const std::vector<NavMetrics>& metrics,
                                const std::vector<double>& returns, double body_length);
nlohmann::json nav_summary_json(const NavSummary& s);

}  // namespace squama
