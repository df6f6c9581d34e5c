// What a task reports about its episodes, the same for every task: each
// episode leaves EpisodeMetrics (sums the task defines: counts, distances,
// times), and the task turns a set of episodes into a TaskSummary of named
// metrics (rates, speeds). Training, evaluation, design search, co-design and
// the run files see only these, so a new task (maze, delivery, skiing) plugs
// in by defining its sums and its summary (Environment::summarize).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/io/json_reader.h"

namespace squama {

struct EpisodeMetrics {
  std::vector<double> sums;  // the task's own; the same length every episode
  double seconds = 0.0;      // simulated episode length
  bool diverged = false;
};

struct Metric {
  std::string name;  // snake_case with its unit, e.g. speed_m_s
  double value = 0.0;
};

struct TaskSummary {
  int episodes = 0;
  int diverged = 0;  // episodes whose simulation diverged
  double mean_return = 0.0;
  std::vector<Metric> metrics;  // the task's, in its order; the first two are its headline

  // The named metric; throws std::out_of_range naming it when absent.
  double operator[](std::string_view name) const;
  const double* find(std::string_view name) const;
};

// episodes, diverged_episodes, mean_return and every metric as a flat object
// (eval.json, best_design.json).
nlohmann::json task_summary_json(const TaskSummary& s);
// The same with the metrics as an ordered list ([[name, value], ...]) for
// checkpoints, and its reader.
nlohmann::json task_summary_record(const TaskSummary& s);
TaskSummary task_summary_from_record(const JsonReader& j);
// "success_rate 0.903, speed_m_s 0.104" for progress lines: the first
// `headline` metrics (and the diverged episodes, if any); summary_text puts
// "return 8.1, " before it.
std::string metrics_text(const TaskSummary& s, int headline = 2);
std::string summary_text(const TaskSummary& s, int headline = 2);
// Sums, diverged count and mean return over episodes: the part of a summary
// every task shares.
TaskSummary summary_base(const std::vector<EpisodeMetrics>& episodes, const std::vector<double>& returns);
// The mean over episodes of each of the first `count` sums (0 for none).
std::vector<double> mean_sums(const std::vector<EpisodeMetrics>& episodes, int count);

}  // namespace squama
