#include "engine/design/design_loop.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/design/design_table.h"
#include "engine/io/json_reader.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json record_json(const DesignRecord& r) {
  nlohmann::json refreshed = nlohmann::json::array();
  for (const auto& [at, score] : r.refreshed) refreshed.push_back({at, score});
  return {{"evaluation", r.evaluation},
          {"round", r.round},
          {"restart", r.restart},
          {"orientation_rad", r.orientation},
          {"score", r.diverged ? nlohmann::json(nullptr) : nlohmann::json(r.score)},
          {"score_se", number_or_null(r.score_se)},
          {"refreshed", refreshed},
          {"eval", task_summary_record(r.eval)},
          {"region_length", number_or_null(r.region_length)},
          {"control_steps", r.control_steps},
          {"eval_control_steps", r.eval_control_steps},
          {"wall_seconds", r.wall_seconds}};
}

// One record as record_json writes it; `previous` for the consistency checks.
DesignRecord record_from_json(const JsonReader& j, size_t links, int index, const DesignRecord* previous,
                              const std::vector<std::string>& metric_names) {
  constexpr long long kMax = std::numeric_limits<long long>::max();
  DesignRecord r;
  r.evaluation = static_cast<int>(j["evaluation"].integer(index, index));
  r.round = static_cast<int>(j["round"].integer(previous ? previous->round : 0, kMax));
  r.restart = static_cast<int>(j["restart"].integer(0, std::numeric_limits<int>::max()));
  r.orientation = j["orientation_rad"].numbers(links);
  r.score = j["score"].number_or_null();
  r.diverged = !std::isfinite(r.score);
  r.score_se = j["score_se"].number_or_null();
  const JsonReader refreshed = j["refreshed"];
  for (size_t k = 0; k < refreshed.size(); ++k) {
    const JsonReader f = refreshed[k];
    f.size(2);
    r.refreshed.emplace_back(static_cast<int>(f[0].integer(0, index - 1)), f[1].number());
  }
  r.eval = task_summary_from_record(j["eval"]);
  std::vector<std::string> names;
  for (const Metric& m : r.eval.metrics) names.push_back(m.name);
  if (names != metric_names)
    j["eval"]["metrics"].error(fmt::format("expected the task's metrics [{}], found [{}]",
                                           fmt::join(metric_names, ", "), fmt::join(names, ", ")));
  r.region_length = j["region_length"].number_or_null();
  r.control_steps = j["control_steps"].integer(previous ? previous->control_steps : 0, kMax);
  r.eval_control_steps = j["eval_control_steps"].integer(previous ? previous->eval_control_steps : 0, kMax);
  r.wall_seconds = j["wall_seconds"].non_negative();
  return r;
}

}  // namespace

DesignLoop::DesignLoop(const Project& p, DesignLoopSettings s)
    : p_(p), settings_(std::move(s)), worst_(std::numeric_limits<double>::infinity()),
      t0_(std::chrono::steady_clock::now()) {
  if (settings_.evaluations < 1) throw UserError("evaluations: must be at least 1");
  if (settings_.resume) load();
}

void DesignLoop::load() {
  const fs::path ckpt = fs::path(settings_.out_dir) / "checkpoint.json";
  const std::string file = ckpt.string();
  if (!fs::exists(ckpt)) throw UserError(file + ": no checkpoint to resume (run without --resume first)");
  const nlohmann::json j = read_json_file(file);
  const JsonReader in(file, j);
  if (!j.is_object()) in.fail("a JSON object (a squama checkpoint)");
  auto expect = [&](const std::string& key, const nlohmann::json& want) {
    if (!j.contains(key) || j[key] != want)
      throw UserError(fmt::format("{}: {}: the checkpoint has {}, this run {} (resume with the same options)", file,
                                  key, j.contains(key) ? j[key].dump() : "nothing", want.dump()));
  };
  expect("format", settings_.format);
  for (auto it = settings_.identity.begin(); it != settings_.identity.end(); ++it) expect(it.key(), it.value());
  const JsonReader records = in["records"];
  const size_t n = records.size();
  if (n > static_cast<size_t>(settings_.evaluations))
    records.fail(fmt::format("at most {} records (this run's budget)", settings_.evaluations));
  for (size_t k = 0; k < n; ++k)
    cached_.push_back(record_from_json(records[k], p_.links.size(), static_cast<int>(k),
                                       cached_.empty() ? nullptr : &cached_.back(), settings_.metric_names));
  payload_ = j.value("payload", nlohmann::json(nullptr));
}

const DesignRecord* DesignLoop::replay(int e, const std::vector<double>& orientation) const {
  if (e < 0 || e >= recorded()) return nullptr;
  const DesignRecord& r = cached_[static_cast<size_t>(e)];
  if (r.orientation != orientation)
    throw UserError(fmt::format("{}: evaluation {}: the replayed design differs from the recorded one (the project, "
                                "method or seed changed since the checkpoint)",
                                (fs::path(settings_.out_dir) / "checkpoint.json").string(), e));
  return &r;
}

const std::vector<double>& DesignLoop::recorded_design(int e) const {
  return cached_.at(static_cast<size_t>(e)).orientation;
}

DesignRecord& DesignLoop::add(DesignRecord r) {
  r.evaluation = size();
  std::fill(fresh_.begin(), fresh_.end(), false);
  for (const auto& [at, score] : r.refreshed) {
    latest_.at(static_cast<size_t>(at)) = score;
    fresh_[static_cast<size_t>(at)] = true;
  }
  if (!r.diverged) worst_ = std::min(worst_, r.score);
  latest_.push_back(r.diverged ? kNaN : r.score);
  fresh_.push_back(true);
  best_ = -1;
  for (size_t i = 0; i < latest_.size(); ++i)
    if (std::isfinite(latest_[i]) && (best_ < 0 || latest_[i] > latest_[static_cast<size_t>(best_)]))
      best_ = static_cast<int>(i);
  r.best_score = best_ < 0 ? kNaN : latest_[static_cast<size_t>(best_)];
  result_.history.push_back(std::move(r));
  result_.best = std::max(best_, 0);
  return result_.history.back();
}

DesignRunResult DesignLoop::result() const {
  DesignRunResult out = result_;
  out.finished = done();
  return out;
}

void DesignLoop::write(const nlohmann::json& payload) const {
  const fs::path dir = settings_.out_dir;
  write_file_atomic(dir / "design_history.csv", design_history_csv(p_, result_.history));
  const DesignRecord& b = result_.history.at(static_cast<size_t>(result_.best));
  nlohmann::json best = settings_.identity;
  best["orientation_deg"] = to_degrees(b.orientation);
  best["orientation_rad"] = b.orientation;  // exact: `simulate --design` reproduces the score bit for bit
  best["score"] = best_ < 0 ? nlohmann::json(nullptr) : nlohmann::json(latest_[static_cast<size_t>(best_)]);
  best["objective"] = settings_.objective;
  best["evaluation"] = b.evaluation;
  best["round"] = b.round;
  if (b.eval.episodes > 0) best["eval"] = task_summary_json(b.eval);
  write_file_atomic(dir / "best_design.json", best.dump(2) + "\n");
  nlohmann::json ck = settings_.identity;
  ck["format"] = settings_.format;
  ck["records"] = nlohmann::json::array();
  for (const DesignRecord& r : result_.history) ck["records"].push_back(record_json(r));
  ck["payload"] = payload;
  write_file_atomic(dir / "checkpoint.json", ck.dump() + "\n");
}

void DesignLoop::progress(const std::string& head, double work_done, double work_left) const {
  if (!settings_.progress || result_.history.empty()) return;
  const DesignRecord& b = result_.history[static_cast<size_t>(result_.best)];
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  std::string line = head;
  if (best_ >= 0)
    line += fmt::format("  best {:.4g} at ({}) deg", latest_[static_cast<size_t>(best_)], degrees_text(b.orientation));
  const double side = result_.history.back().region_length;
  if (std::isfinite(side)) line += fmt::format("  tr {:.3g} deg", rad_to_deg(side));
  const double eta = work_done > 0 ? elapsed / work_done * work_left : 0.0;
  line += fmt::format("  wall {:.0f} s  ETA {:.0f} s", result_.history.back().wall_seconds, eta);
  settings_.progress(line);
}

std::string design_history_csv(const Project& p, const std::vector<DesignRecord>& history) {
  const bool episodes = !history.empty() && history[0].eval.episodes > 0;
  std::string out = "iteration,evaluation,restart" + link_degree_header(p) +
                    ",score,score_se,centre,centre_score,best_score,tr_side_deg,diverged";
  if (episodes) {
    for (const Metric& m : history[0].eval.metrics) out += "," + m.name;
    out += ",diverged_episodes";
  }
  out += ",control_steps,eval_control_steps,wall_seconds\n";
  for (const DesignRecord& r : history) {
    // The last earlier design re-scored at this evaluation (empty when none was).
    const std::string centre = r.refreshed.empty() ? ","
                                                   : fmt::format("{},{}", r.refreshed.back().first,
                                                                 csv_number(r.refreshed.back().second));
    out += fmt::format("{},{},{}{},{},{},{},{},{},{}", r.round, r.evaluation, r.restart, degree_cells(r.orientation),
                       csv_number(r.score), csv_number(r.score_se), centre, csv_number(r.best_score),
                       csv_number(rad_to_deg(r.region_length)), r.diverged ? 1 : 0);
    if (episodes) {
      for (const Metric& m : r.eval.metrics) out += "," + csv_number(m.value);
      out += fmt::format(",{}", r.eval.diverged);
    }
    out += fmt::format(",{},{},{:.3f}\n", r.control_steps, r.eval_control_steps, r.wall_seconds);
  }
  return out;
}

}  // namespace squama
