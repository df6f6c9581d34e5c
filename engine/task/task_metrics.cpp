#include "engine/task/task_metrics.h"

#include <algorithm>

#include <fmt/format.h>

#include <stdexcept>


namespace squama {

const double* TaskSummary::find(std::string_view name) const {
  for (const Metric& m : metrics)
    if (m.name == name) return &m.value;
  return nullptr;
}

double TaskSummary::operator[](std::string_view name) const {
  if (const double* v = find(name)) return *v;
  throw std::out_of_range(fmt::format("task summary: no metric '{}'", name));
}

nlohmann::json task_summary_json(const TaskSummary& s) {
  nlohmann::json j = {{"episodes", s.episodes}, {"diverged_episodes", s.diverged}, {"mean_return", s.mean_return}};
  for (const Metric& m : s.metrics) j[m.name] = m.value;
  return j;
}

nlohmann::json task_summary_record(const TaskSummary& s) {
  nlohmann::json metrics = nlohmann::json::array();
  for (const Metric& m : s.metrics) metrics.push_back({m.name, m.value});
  return {{"episodes", s.episodes}, {"diverged_episodes", s.diverged}, {"mean_return", s.mean_return},
          {"metrics", metrics}};
}

TaskSummary task_summary_from_record(const JsonReader& j) {
  TaskSummary s;
  s.episodes = static_cast<int>(j["episodes"].integer(0, 1'000'000'000));
  s.diverged = static_cast<int>(j["diverged_episodes"].integer(0, s.episodes));
  s.mean_return = j["mean_return"].number();
  const JsonReader metrics = j["metrics"];
  for (size_t i = 0; i < metrics.size(); ++i) {
    const JsonReader m = metrics[i];
    m.size(2);
    s.metrics.push_back({m[0].string(), m[1].number()});
  }
  return s;
}

std::string metrics_text(const TaskSummary& s, int headline) {
  std::string out;
  for (int i = 0; i < headline && i < static_cast<int>(s.metrics.size()); ++i)
    out += fmt::format("{}{} {:.4g}", i > 0 ? ", " : "", s.metrics[static_cast<size_t>(i)].name,
                       s.metrics[static_cast<size_t>(i)].value);
  if (s.diverged > 0) out += fmt::format("{}{} diverged", out.empty() ? "" : ", ", s.diverged);
  return out;
}

std::string summary_text(const TaskSummary& s, int headline) {
  const std::string metrics = metrics_text(s, headline);
  return fmt::format("return {:.3f}{}{}", s.mean_return, metrics.empty() ? "" : ", ", metrics);
}

TaskSummary summary_base(const std::vector<EpisodeMetrics>& episodes, const std::vector<double>& returns) {
  TaskSummary s;
  s.episodes = static_cast<int>(episodes.size());
  for (const EpisodeMetrics& m : episodes) s.diverged += m.diverged ? 1 : 0;
  for (double r : returns) s.mean_return += r;
  if (!returns.empty()) s.mean_return /= static_cast<double>(returns.size());
  return s;
}

std::vector<double> mean_sums(const std::vector<EpisodeMetrics>& episodes, int count) {
  std::vector<double> mean(static_cast<size_t>(count), 0.0);
  for (const EpisodeMetrics& e : episodes)
    for (int k = 0; k < count && k < static_cast<int>(e.sums.size()); ++k) mean[k] += e.sums[k];
  const double n = std::max<double>(1.0, static_cast<double>(episodes.size()));
  for (double& v : mean) v /= n;
  return mean;
}

}  // namespace squama
