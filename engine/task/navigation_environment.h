// What every navigation task shares: it keeps its episode's NavMetrics, and
// reports and summarizes them the same way (nav_summary.h).
#pragma once

#include <vector>

#include "engine/task/environment.h"
#include "engine/task/nav_summary.h"

namespace squama {

class NavigationEnvironment : public Environment {
 public:
  EpisodeMetrics metrics() const override { return nav_episode_metrics(metrics_); }
  TaskSummary summarize(const std::vector<EpisodeMetrics>& episodes, const std::vector<double>& returns) const override {
    return summarize_navigation(episodes, returns, body_length());
  }
  const NavMetrics& nav_metrics() const { return metrics_; }

 protected:
  NavMetrics metrics_;  // of the episode so far; the task resets and fills it
};

}  // namespace squama
