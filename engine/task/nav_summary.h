// Navigation metrics (point navigation and its stand-ins; the paper's Fig. 6
// metric is the speed). An episode ends with one target pending unless it
// ended on an arrival. Over episodes: success rate = targets reached /
// targets attempted, where every episode attempts its reached targets plus
// the one pending at its end; speed = completed start-to-target distance /
// time spent on completed targets (the paper's metric; it only sees
// completed targets, so a policy that reaches few targets by chance can still
// score a high speed); net speed = completed distance / all episode time,
// which counts the time spent failing.
#pragma once

#include <string>
#include <vector>

#include "engine/task/task_metrics.h"

namespace squama {

struct NavMetrics {
  int targets_reached = 0;
  double completed_distance = 0.0;  // m, start-to-target distances of reached targets
  double completed_time = 0.0;      // s, time spent on reached targets
  double seconds = 0.0;             // s, episode length so far
  bool diverged = false;
};

// sums: targets_reached, completed_distance, completed_time.
EpisodeMetrics nav_episode_metrics(const NavMetrics& m);

// Metrics, in this order: success_rate, speed_m_s, net_speed_m_s,
// targets_reached, targets_per_episode, speed_body_lengths_s.
TaskSummary summarize_navigation(const std::vector<EpisodeMetrics>& episodes, const std::vector<double>& returns,
                                 double body_length);

// "success rate 0.903, 14 targets in 16 episodes, speed 0.1040 m/s (0.3467
// body lengths/s), net speed 0.0870 m/s": a navigation summary for people
// (another task's summary: its metrics by name).
std::string nav_summary_line(const TaskSummary& s);

}  // namespace squama
