#include "engine/task/nav_summary.h"

#include <catch2/catch.hpp>

using namespace squama;

TEST_CASE(
    "nav summary: success counts the pending target, speed only completed ones, net speed all "
    "time") {
  // Episode 1: 3 targets of 0.5 m in 12 s of a 30 s episode. Episode 2: none in 30 s.
  const std::vector<EpisodeMetrics> eps = {nav_episode_metrics({3, 1.5, 12.0, 30.0, false}),
                                           nav_episode_metrics({0, 0.0, 0.0, 30.0, false})};
  const TaskSummary s = summarize_navigation(eps, {4.0, 0.5}, 0.5);
  CHECK(s.episodes == 2);
  CHECK(s.mean_return == 2.25);
  CHECK(s["success_rate"] == Approx(3.0 / (3.0 + 2.0)));  // 3 reached of 5 attempted
  CHECK(s["speed_m_s"] == Approx(1.5 / 12.0));
  CHECK(s["net_speed_m_s"] == Approx(1.5 / 60.0));
  CHECK(s["targets_reached"] == 3.0);
  CHECK(s["targets_per_episode"] == 1.5);
  CHECK(s["speed_body_lengths_s"] == Approx(1.5 / 12.0 / 0.5));
  CHECK(s.metrics[0].name == "success_rate");  // the headline pair
  CHECK(s.metrics[1].name == "speed_m_s");
}

TEST_CASE("nav summary: no episodes or no completed target give zeros, not NaN") {
  const TaskSummary none = summarize_navigation({}, {}, 1.0);
  CHECK(none["success_rate"] == 0.0);
  CHECK(none["speed_m_s"] == 0.0);
  CHECK(none["net_speed_m_s"] == 0.0);
  const TaskSummary failed =
      summarize_navigation({nav_episode_metrics({0, 0.0, 0.0, 30.0, true})}, {0.1}, 1.0);
  CHECK(failed["speed_m_s"] == 0.0);
  CHECK(failed.diverged == 1);
}

TEST_CASE("nav summary: the line for people") {
  const TaskSummary s = summarize_navigation({nav_episode_metrics({14, 1.4, 10.0, 30.0, false}),
                                              nav_episode_metrics({0, 0.0, 0.0, 5.0, true})},
                                             {1.0, 0.0}, 0.3);
  CHECK(nav_summary_line(s) ==
        "success rate 0.875, 14 targets in 2 episodes, speed 0.1400 m/s (0.4667 body lengths/s), "
        "net speed "
        "0.0400 m/s (1 diverged)");
}
