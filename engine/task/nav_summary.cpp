#include "engine/task/nav_summary.h"

namespace squama {

NavSummary summarize_navigation(const std::vector<NavMetrics>& metrics,
                                const std::vector<double>& returns, double body_length) {
  NavSummary s;
  s.episodes = static_cast<int>(metrics.size());
  double distance = 0, time = 0, seconds = 0;
  for (const NavMetrics& m : metrics) {
    s.targets_reached += m.targets_reached;
    s.diverged += m.diverged ? 1 : 0;
    distance += m.completed_distance;
    time += m.completed_time;
    seconds += m.seconds;
  }
  if (seconds > 0) s.net_speed = distance / seconds;
  for (double r : returns) s.mean_return += r;
  if (!returns.empty()) s.mean_return /= double(returns.size());
  if (s.episodes > 0) {
    s.success_rate = double(s.targets_reached) / double(s.targets_reached + s.episodes);
    s.targets_per_episode = double(s.targets_reached) / s.episodes;
  }
  if (time > 0) {
    s.speed = distance / time;
    s.speed_body_lengths = s.speed / body_length;
  }
  return s;
}

nlohmann::json nav_summary_json(const NavSummary& s) {
  return {{"episodes", s.episodes},
          {"targets_reached", s.targets_reached},
          {"targets_per_episode", s.targets_per_episode},
          {"success_rate", s.success_rate},
          {"speed_m_s", s.speed},
          {"speed_body_lengths_s", s.speed_body_lengths},
          {"net_speed_m_s", s.net_speed},
          {"mean_return", s.mean_return},
          {"diverged_episodes", s.diverged}};
}

}  // namespace squama
