#include "engine/task/nav_summary.h"

#include <fmt/format.h>

namespace squama {

EpisodeMetrics nav_episode_metrics(const NavMetrics& m) {
  return {{static_cast<double>(m.targets_reached), m.completed_distance, m.completed_time}, m.seconds, m.diverged};
}

TaskSummary summarize_navigation(const std::vector<EpisodeMetrics>& episodes, const std::vector<double>& returns,
                                 double body_length) {
  TaskSummary s = summary_base(episodes, returns);
  double targets = 0, distance = 0, time = 0, seconds = 0;
  for (const EpisodeMetrics& m : episodes) {
    targets += m.sums.at(0);
    distance += m.sums.at(1);
    time += m.sums.at(2);
    seconds += m.seconds;
  }
  const double n = s.episodes;
  const double speed = time > 0 ? distance / time : 0.0;
  s.metrics = {{"success_rate", n > 0 ? targets / (targets + n) : 0.0},
               {"speed_m_s", speed},
               {"net_speed_m_s", seconds > 0 ? distance / seconds : 0.0},
               {"targets_reached", targets},
               {"targets_per_episode", n > 0 ? targets / n : 0.0},
               {"speed_body_lengths_s", speed / body_length}};
  return s;
}

std::string nav_summary_line(const TaskSummary& s) {
  // Another task's summary (delivery): every metric by name.
  if (!s.find("targets_reached") || !s.find("speed_m_s"))
    return fmt::format("{} episodes: {}", s.episodes, summary_text(s, static_cast<int>(s.metrics.size())));
  return fmt::format(
      "success rate {:.3f}, {:.0f} targets in {} episodes, speed {:.4f} m/s ({:.4f} body lengths/s), net speed "
      "{:.4f} m/s{}",
      s["success_rate"], s["targets_reached"], s.episodes, s["speed_m_s"], s["speed_body_lengths_s"],
      s["net_speed_m_s"], s.diverged > 0 ? fmt::format(" ({} diverged)", s.diverged) : "");
}

}  // namespace squama
