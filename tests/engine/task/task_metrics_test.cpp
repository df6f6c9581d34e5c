#include "engine/task/task_metrics.h"

#include <catch2/catch.hpp>

#include <stdexcept>

#include "engine/io/json_reader.h"
#include "engine/util/user_error.h"

using namespace squama;

namespace {

TaskSummary sample() {
  TaskSummary s;
  s.episodes = 16;
  s.diverged = 2;
  s.mean_return = 8.125;
  s.metrics = {{"success_rate", 0.90312}, {"speed_m_s", 0.104}, {"net_speed_m_s", 0.087}};
  return s;
}

}  // namespace

TEST_CASE("task metrics: a metric is found by name, a missing one throws naming it") {
  const TaskSummary s = sample();
  CHECK(s["speed_m_s"] == 0.104);
  CHECK(*s.find("net_speed_m_s") == 0.087);
  CHECK(s.find("falls") == nullptr);
  CHECK_THROWS_WITH(s["falls"], "task summary: no metric 'falls'");
}

TEST_CASE(
    "task metrics: the flat JSON and the ordered record keep every value, the record reads back "
    "equal") {
  const TaskSummary s = sample();
  const nlohmann::json flat = task_summary_json(s);
  CHECK(flat["episodes"] == 16);
  CHECK(flat["diverged_episodes"] == 2);
  CHECK(flat["success_rate"] == 0.90312);
  const nlohmann::json record = task_summary_record(s);
  const TaskSummary back = task_summary_from_record(JsonReader("checkpoint.json", record));
  CHECK(back.episodes == s.episodes);
  CHECK(back.diverged == s.diverged);
  CHECK(back.mean_return == s.mean_return);
  REQUIRE(back.metrics.size() == 3);
  for (size_t i = 0; i < 3; ++i) {
    CHECK(back.metrics[i].name == s.metrics[i].name);  // order kept: the first two are the headline
    CHECK(back.metrics[i].value == s.metrics[i].value);
  }
}

TEST_CASE("task metrics: a record with more diverged than episodes is rejected") {
  nlohmann::json record = task_summary_record(sample());
  record["diverged_episodes"] = 17;
  CHECK_THROWS_AS(task_summary_from_record(JsonReader("c.json", record)), UserError);
}

TEST_CASE("task metrics: progress text shows the headline metrics and any diverged episodes") {
  TaskSummary s = sample();
  CHECK(metrics_text(s) == "success_rate 0.9031, speed_m_s 0.104, 2 diverged");
  CHECK(summary_text(s, 1) == "return 8.125, success_rate 0.9031, 2 diverged");
  s.diverged = 0;
  CHECK(summary_text(s, 0) == "return 8.125");
}

TEST_CASE(
    "task metrics: the shared base counts episodes and diverged ones and averages the returns") {
  const std::vector<EpisodeMetrics> eps = {{{1}, 30, false}, {{0}, 12, true}, {{2}, 30, false}};
  const TaskSummary s = summary_base(eps, {1.0, 2.0, 6.0});
  CHECK(s.episodes == 3);
  CHECK(s.diverged == 1);
  CHECK(s.mean_return == 3.0);
  CHECK(s.metrics.empty());
  CHECK(summary_base({}, {}).mean_return == 0.0);
}
