#include "engine/learn/checkpoint.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "engine/io/json_reader.h"
#include "engine/util/user_error.h"

namespace squama {

using nlohmann::json;

namespace {

json vec(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// A numeric vector of the expected size; finite values (non-negative with `non_negative`).
void read_vec(const JsonReader& j, Eigen::VectorXd& v, bool non_negative = false) {
  const size_t n = j.size(static_cast<size_t>(v.size()));
  for (size_t i = 0; i < n; ++i)
    v[static_cast<Eigen::Index>(i)] = non_negative ? j[i].non_negative() : j[i].number();
}

Rng::State read_rng(const JsonReader& j) {
  j.size(4);
  Rng::State s{};
  for (size_t i = 0; i < 4; ++i) {
    if (!j[i].raw().is_number_unsigned()) j[i].fail("an unsigned 64-bit integer (a random stream's state)");
    s[i] = j[i].raw().get<std::uint64_t>();
  }
  if (s == Rng::State{}) j.error("a random stream's state must not be all zeros");
  return s;
}

json rms_json(const RunningMeanStd& s) {
  return {{"mean", vec(s.mean)}, {"var", vec(s.var)}, {"count", s.count}};
}

void read_rms(const JsonReader& j, RunningMeanStd& s) {
  read_vec(j["mean"], s.mean);
  read_vec(j["var"], s.var, /*non_negative=*/true);
  s.count = j["count"].number();
  if (!(s.count > 0)) j["count"].fail("a finite count > 0");
}

json config_json(const PpoConfig& c) {
  return {{"seed", c.seed},
          {"total_steps", c.total_steps},
          {"envs", c.envs},
          {"steps_per_env", c.steps_per_env},
          {"hidden", c.hidden}};
}

}  // namespace

std::string curves_csv(const std::vector<CurveRow>& rows) {
  std::string out = "iteration,control_steps,mean_return";
  if (!rows.empty())
    for (const Metric& m : rows[0].metrics) out += "," + m.name;
  out += ",episodes,wall_seconds\n";
  for (const CurveRow& r : rows) {
    out += fmt::format("{},{},{:.6g}", r.iteration, r.control_steps, r.mean_return);
    for (const Metric& m : r.metrics) out += fmt::format(",{:.6g}", m.value);
    out += fmt::format(",{},{:.3f}\n", r.episodes, r.wall_seconds);
  }
  return out;
}

json checkpoint_json(const PpoConfig& cfg, const PpoState& s, const std::vector<EnvSlot>& slots,
                     const std::vector<CurveRow>& curves, double wall_seconds) {
  json rng_envs = json::array();
  for (const EnvSlot& e : slots)
    rng_envs.push_back({{"task", e.task_rng.state()}, {"noise", e.noise_rng.state()}});
  json rows = json::array(), names = json::array();
  if (!curves.empty())
    for (const Metric& m : curves[0].metrics) names.push_back(m.name);
  for (const CurveRow& r : curves) {
    json values = json::array();
    for (const Metric& m : r.metrics) values.push_back(m.value);
    rows.push_back({r.iteration, r.control_steps, r.mean_return, values, r.episodes, r.wall_seconds});
  }
  return {{"format", "squama-checkpoint-2"},
          {"config", config_json(cfg)},
          {"iteration", s.iteration},
          {"control_steps", s.control_steps},
          {"wall_seconds", wall_seconds},
          {"params", vec(s.ac.params)},
          {"adam", {{"m", vec(s.adam.m)}, {"v", vec(s.adam.v)}, {"t", s.adam.t}}},
          {"obs_rms", rms_json(s.obs_norm.stats)},
          {"return_rms", rms_json(s.rewards.stats)},
          {"rng", {{"shuffle", s.shuffle_rng.state()}, {"envs", rng_envs}}},
          {"curve_metrics", names},
          {"curves", rows}};
}

void restore_checkpoint(const JsonReader& doc, const PpoConfig& cfg, PpoState& s, std::vector<EnvSlot>& slots,
                        std::vector<CurveRow>& curves, double& wall_seconds) {
  const std::string& file = doc.file();
  if (!doc.has("format") || doc["format"].raw() != "squama-checkpoint-2")
    doc.error("format: expected \"squama-checkpoint-2\" (a training checkpoint written by this squama version)");
  const json want = config_json(cfg);
  const JsonReader config = doc["config"];
  for (auto it = want.begin(); it != want.end(); ++it)
    if (config[it.key()].raw() != it.value())
      throw_user_error(file, 0, config[it.key()].path(),
                       fmt::format("the checkpoint was made with {}, this run asks for {} (resume with the same "
                                   "options, or use a new --out)",
                                   config[it.key()].raw().dump(), it.value().dump()));
  s.iteration = static_cast<int>(doc["iteration"].integer(0, cfg.iterations()));
  const long long steps = static_cast<long long>(s.iteration) * cfg.batch();
  s.control_steps = doc["control_steps"].integer(0, std::numeric_limits<long long>::max());
  // Consistency: every completed iteration is one batch of control steps, no
  // more than the run's budget; Adam takes epochs x minibatches steps an iteration.
  if (s.control_steps != steps)
    doc["control_steps"].fail(fmt::format("iteration x {} = {}", cfg.batch(), steps));
  wall_seconds = doc["wall_seconds"].non_negative();
  read_vec(doc["params"], s.ac.params);
  read_vec(doc["adam"]["m"], s.adam.m);
  read_vec(doc["adam"]["v"], s.adam.v, /*non_negative=*/true);
  const long adam_t = static_cast<long>(s.iteration) * cfg.epochs * cfg.minibatches;
  s.adam.t = static_cast<long>(doc["adam"]["t"].integer(adam_t, adam_t));
  read_rms(doc["obs_rms"], s.obs_norm.stats);
  s.obs_norm.pin_fixed();
  read_rms(doc["return_rms"], s.rewards.stats);
  s.shuffle_rng.set_state(read_rng(doc["rng"]["shuffle"]));
  const JsonReader envs = doc["rng"]["envs"];
  envs.size(slots.size());
  for (size_t e = 0; e < slots.size(); ++e) {
    slots[e].task_rng.set_state(read_rng(envs[e]["task"]));
    slots[e].noise_rng.set_state(read_rng(envs[e]["noise"]));
  }
  curves.clear();
  const JsonReader names_in = doc["curve_metrics"];
  std::vector<std::string> names;
  for (size_t i = 0; i < names_in.size(); ++i) names.push_back(names_in[i].string());
  const JsonReader rows = doc["curves"];
  if (rows.size() > static_cast<size_t>(s.iteration)) rows.fail(fmt::format("at most {} rows (one per iteration)", s.iteration));
  for (size_t k = 0; k < rows.size(); ++k) {
    const JsonReader r = rows[k];
    r.size(6);
    CurveRow c;
    c.iteration = static_cast<int>(r[0].integer(0, s.iteration));
    c.control_steps = r[1].integer(0, s.control_steps);
    c.mean_return = r[2].number();
    const std::vector<double> values = r[3].numbers(names.size());
    for (size_t i = 0; i < names.size(); ++i) c.metrics.push_back({names[i], values[i]});
    c.episodes = static_cast<int>(r[4].integer(0, std::numeric_limits<int>::max()));
    c.wall_seconds = r[5].non_negative();
    curves.push_back(std::move(c));
  }
}

}  // namespace squama
