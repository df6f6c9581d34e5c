#include "engine/task/task_metrics.h"

#include <fmt/format.h>

#include <stdexcept>

#include "engine/util/user_error.h"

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

TaskSummary task_summary_from_record(const nlohmann::json& j, const std::string& where) {
  TaskSummary s;
  try {
    s.episodes = j.at("episodes").get<int>();
    s.diverged = j.at("diverged_episodes").get<int>();
    s.mean_return = j.at("mean_return").get<double>();
    for (const nlohmann::json& m : j.at("metrics")) {
      if (!m.is_array() || m.size() != 2) throw UserError(where + ".metrics: expected [name, value] pairs");
      s.metrics.push_back({m.at(0).get<std::string>(), m.at(1).get<double>()});
    }
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: {} (expected episodes, diverged_episodes, mean_return and metrics)", where,
                                e.what()));
  }
  if (s.episodes < 0 || s.diverged < 0 || s.diverged > s.episodes)
    throw UserError(fmt::format("{}: episodes {} and diverged_episodes {} do not fit", where, s.episodes, s.diverged));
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

}  // namespace squama
