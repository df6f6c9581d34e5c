#include "engine/learn/checkpoint.h"

#include <fmt/format.h>

#include <cmath>

#include "engine/util/user_error.h"

namespace squama {

using nlohmann::json;

namespace {

json vec(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// A numeric vector of the expected size; finite values (non-negative with `non_negative`).
void read_vec(const std::string& file, const json& j, const std::string& field,
              Eigen::VectorXd& v, bool non_negative = false) {
  if (!j.is_array()) throw_user_error(file, 0, field, fmt::format("must be an array of {} numbers", v.size()));
  if (j.size() != size_t(v.size()))
    throw_user_error(file, 0, field, fmt::format("has {} values, expected {}", j.size(), v.size()));
  for (size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number())
      throw_user_error(file, 0, fmt::format("{}[{}]", field, i), fmt::format("must be a number (found {})", j[i].dump()));
    const double x = j[i].get<double>();
    if (!std::isfinite(x) || (non_negative && x < 0))
      throw_user_error(file, 0, fmt::format("{}[{}]", field, i),
                       fmt::format("must be a finite number{} (found {})", non_negative ? " >= 0" : "", x));
    v[static_cast<Eigen::Index>(i)] = x;
  }
}

json rms_json(const RunningMeanStd& s) {
  return {{"mean", vec(s.mean)}, {"var", vec(s.var)}, {"count", s.count}};
}

void read_rms(const std::string& file, const json& j, const std::string& field, RunningMeanStd& s) {
  read_vec(file, j.at("mean"), field + ".mean", s.mean);
  read_vec(file, j.at("var"), field + ".var", s.var, /*non_negative=*/true);
  s.count = j.at("count").get<double>();
  if (!(s.count > 0) || !std::isfinite(s.count))
    throw_user_error(file, 0, field + ".count", fmt::format("must be a finite count > 0 (found {})", s.count));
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

void restore_checkpoint(const std::string& file, const json& doc, const PpoConfig& cfg, PpoState& s,
                        std::vector<EnvSlot>& slots, std::vector<CurveRow>& curves,
                        double& wall_seconds) {
  try {
    if (doc.value("format", "") != "squama-checkpoint-2")
      throw_user_error(file, 0, "format", "must be \"squama-checkpoint-2\" (written by this squama version)");
    const json want = config_json(cfg);
    for (auto it = want.begin(); it != want.end(); ++it)
      if (doc.at("config").at(it.key()) != it.value())
        throw_user_error(
            file, 0, "config." + it.key(),
            fmt::format(
                "the checkpoint was made with {}, this run asks for {} (resume with the same "
                "options, or use a new --out)",
                doc["config"][it.key()].dump(), it.value().dump()));
    s.iteration = doc.at("iteration").get<int>();
    s.control_steps = doc.at("control_steps").get<long long>();
    wall_seconds = doc.at("wall_seconds").get<double>();
    // Consistency: every completed iteration is one batch of control steps, no
    // more than the run's budget; Adam takes epochs x minibatches steps an iteration.
    if (s.iteration < 0 || s.iteration > cfg.iterations())
      throw_user_error(file, 0, "iteration", fmt::format("must be within 0 .. {} (found {})", cfg.iterations(), s.iteration));
    if (s.control_steps != static_cast<long long>(s.iteration) * cfg.batch())
      throw_user_error(file, 0, "control_steps",
                       fmt::format("must be iteration x {} = {} (found {})", cfg.batch(),
                                   static_cast<long long>(s.iteration) * cfg.batch(), s.control_steps));
    if (!(wall_seconds >= 0) || !std::isfinite(wall_seconds))
      throw_user_error(file, 0, "wall_seconds", "must be a finite number >= 0");
    read_vec(file, doc.at("params"), "params", s.ac.params);
    read_vec(file, doc.at("adam").at("m"), "adam.m", s.adam.m);
    read_vec(file, doc.at("adam").at("v"), "adam.v", s.adam.v, /*non_negative=*/true);
    s.adam.t = doc["adam"].at("t").get<long>();
    if (s.adam.t < 0 || s.adam.t != static_cast<long>(s.iteration) * cfg.epochs * cfg.minibatches)
      throw_user_error(file, 0, "adam.t",
                       fmt::format("must be iteration x epochs x minibatches = {} (found {})",
                                   static_cast<long>(s.iteration) * cfg.epochs * cfg.minibatches, s.adam.t));
    read_rms(file, doc.at("obs_rms"), "obs_rms", s.obs_norm.stats);
    s.obs_norm.pin_fixed();
    read_rms(file, doc.at("return_rms"), "return_rms", s.rewards.stats);
    s.shuffle_rng.set_state(doc.at("rng").at("shuffle").get<Rng::State>());
    const json& envs = doc["rng"].at("envs");
    if (envs.size() != slots.size())
      throw_user_error(file, 0, "rng.envs", "one entry per environment");
    for (size_t e = 0; e < slots.size(); ++e) {
      slots[e].task_rng.set_state(envs[e].at("task").get<Rng::State>());
      slots[e].noise_rng.set_state(envs[e].at("noise").get<Rng::State>());
    }
    curves.clear();
    const std::vector<std::string> names = doc.at("curve_metrics").get<std::vector<std::string>>();
    for (const json& r : doc.at("curves")) {
      CurveRow c{r.at(0).get<int>(), r.at(1).get<long long>(), r.at(2).get<double>(), {}, r.at(4).get<int>(),
                 r.at(5).get<double>()};
      const std::vector<double> values = r.at(3).get<std::vector<double>>();
      if (values.size() != names.size())
        throw_user_error(file, 0, "curves", fmt::format("row {}: {} metric values for {} names (curve_metrics)",
                                                        curves.size(), values.size(), names.size()));
      for (size_t i = 0; i < names.size(); ++i) c.metrics.push_back({names[i], values[i]});
      curves.push_back(std::move(c));
    }
  } catch (const json::exception& e) {
    throw_user_error(file, 0, "checkpoint", e.what());
  }
}

}  // namespace squama
