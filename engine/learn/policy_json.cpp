#include "engine/learn/policy_json.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "engine/io/json_file.h"
#include "engine/io/json_reader.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

using nlohmann::json;

namespace {

json layers_json(const MlpLayout& m, const double* p) {
  json layers = json::array();
  for (int l = 0; l < m.layers(); ++l) {
    const auto w = mlp_weights(m, p, l);
    const auto b = mlp_bias(m, p, l);
    json rows = json::array();
    for (int o = 0; o < w.rows(); ++o) {
      json row = json::array();
      for (int i = 0; i < w.cols(); ++i) row.push_back(w(o, i));
      rows.push_back(row);
    }
    layers.push_back({{"weights", rows},
                      {"bias", std::vector<double>(b.data(), b.data() + b.size())},
                      {"activation", l + 1 < m.layers() ? "tanh" : "linear"}});
  }
  return layers;
}

// The layer sizes [inputs, hidden..., outputs] of `layers`, checked: every
// row as long as the first (a short or empty row would be read past its end),
// finite entries, one bias per row, sizes that chain, tanh then linear.
std::vector<int> layer_sizes(const JsonReader& layers) {
  const size_t n = layers.size();
  if (n == 0) layers.fail("a non-empty array of layers");
  std::vector<int> sizes;
  for (size_t l = 0; l < n; ++l) {
    const JsonReader w = layers[l]["weights"];
    const size_t rows = w.size();
    if (rows == 0 || rows > 65536) w.fail("1 to 65536 rows");
    const size_t cols = w[0].size();
    if (cols == 0 || cols > 65536) w[0].fail("1 to 65536 numbers");
    for (size_t o = 0; o < rows; ++o) w[o].numbers(cols);
    layers[l]["bias"].numbers(rows);
    if (l == 0)
      sizes.push_back(static_cast<int>(cols));
    else if (static_cast<int>(cols) != sizes.back())
      w.error(fmt::format("rows have {} inputs, the previous layer has {} outputs", cols, sizes.back()));
    const bool last = l + 1 == n;
    const JsonReader activation = layers[l]["activation"];
    if (activation.string() != (last ? "linear" : "tanh"))
      activation.fail(last ? "\"linear\" (squama policies end with a linear layer)" : "\"tanh\" (hidden layers)");
    sizes.push_back(static_cast<int>(rows));
  }
  return sizes;
}

// After layer_sizes() checked them.
void read_layers(const json& layers, const MlpLayout& m, double* p) {
  for (int l = 0; l < m.layers(); ++l) {
    Eigen::Map<Eigen::MatrixXd> w(p + m.w_off[l], m.sizes[l + 1], m.sizes[l]);
    for (int o = 0; o < w.rows(); ++o)
      for (int i = 0; i < w.cols(); ++i) w(o, i) = layers[l]["weights"][o][i].get<double>();
    for (int o = 0; o < w.rows(); ++o) p[m.b_off[l] + o] = layers[l]["bias"][o].get<double>();
  }
}

// Per entry 1 = passed through unscaled (the design inputs), 0 = normalized.
std::vector<int> fixed_mask(const ObsNormalizer& n) {
  std::vector<int> out(static_cast<size_t>(n.stats.mean.size()), 0);
  for (int i = 0; i < n.stats.mean.size(); ++i) out[static_cast<size_t>(i)] = n.is_fixed(i) ? 1 : 0;
  return out;
}

}  // namespace

json policy_json(const ActorCritic& ac, const ObsNormalizer& n, const ActionScaling& action,
                 const json& observation_layout) {
  const auto& s = n.stats;
  const auto log_std = ac.log_std();
  return {{"format", "squama-policy-1"},
          {"observation",
           {{"mean", std::vector<double>(s.mean.data(), s.mean.data() + s.mean.size())},
            {"var", std::vector<double>(s.var.data(), s.var.data() + s.var.size())},
            {"clip", n.clip},
            {"epsilon", n.epsilon},
            {"fixed", fixed_mask(n)},
            {"count", s.count}}},
          {"observation_layout", observation_layout},
          {"layers", layers_json(ac.actor, ac.p())},
          {"log_std", std::vector<double>(log_std.data(), log_std.data() + log_std.size())},
          {"critic", {{"layers", layers_json(ac.critic, ac.p())}}},
          {"action", {{"scale", action.scale}, {"offset", action.offset}, {"clip", 1.0}}}};
}

Policy read_policy_json(const std::string& file, const json& doc) {
  const JsonReader in(file, doc);
  if (!in.has("format") || in["format"].raw() != "squama-policy-1") in.error("format: expected \"squama-policy-1\"");
  std::vector<int> sizes = layer_sizes(in["layers"]);
  std::vector<int> hidden(sizes.begin() + 1, sizes.end() - 1);
  Policy out;
  out.ac = make_actor_critic(sizes.front(), sizes.back(), hidden);
  read_layers(doc["layers"], out.ac.actor, out.ac.params.data());
  const int na = out.ac.actions();
  if (in.has("log_std")) {
    const std::vector<double> log_std = in["log_std"].numbers(static_cast<size_t>(na), -20.0, 20.0);
    for (int j = 0; j < na; ++j) out.ac.params[out.ac.log_std_off + j] = log_std[static_cast<size_t>(j)];
  }
  if (in.has("critic")) {
    const JsonReader critic = in["critic"]["layers"];
    if (layer_sizes(critic) != std::vector<int>(out.ac.critic.sizes))
      critic.error("must mirror the actor's hidden sizes with one output");
    read_layers(doc["critic"]["layers"], out.ac.critic, out.ac.params.data());
  }
  const JsonReader obs = in["observation"];
  const size_t no = static_cast<size_t>(out.ac.observations());
  out.obs_norm.stats = RunningMeanStd(static_cast<int>(no));
  const std::vector<double> mean = obs["mean"].numbers(no);
  const std::vector<double> var = obs["var"].non_negatives(no);
  for (size_t i = 0; i < no; ++i) {
    out.obs_norm.stats.mean[static_cast<Eigen::Index>(i)] = mean[i];
    out.obs_norm.stats.var[static_cast<Eigen::Index>(i)] = var[i];
  }
  out.obs_norm.stats.count = obs.has("count") ? obs["count"].non_negative() : 1.0;
  out.obs_norm.clip = obs["clip"].number(1e-12, std::numeric_limits<double>::max());
  out.obs_norm.epsilon = obs.has("epsilon") ? obs["epsilon"].non_negative() : 1e-8;
  if (obs.has("fixed")) {
    const JsonReader f = obs["fixed"];
    f.size(no);
    out.obs_norm.fixed.assign(no, 0);
    for (size_t i = 0; i < no; ++i) out.obs_norm.fixed[i] = static_cast<unsigned char>(f[i].integer(0, 1));
  }
  const JsonReader action = in["action"];
  out.action.scale = action["scale"].numbers(static_cast<size_t>(na));
  out.action.offset = action["offset"].numbers(static_cast<size_t>(na));
  return out;
}

Policy load_policy(const std::string& file) {
  return read_policy_json(file, parse_json_text(file, read_file(file)));
}

ActionScaling joint_limit_scaling(const std::vector<double>& lower,
                                  const std::vector<double>& upper) {
  ActionScaling s;
  for (size_t j = 0; j < lower.size(); ++j) {
    s.offset.push_back(0.5 * (lower[j] + upper[j]));
    s.scale.push_back(0.5 * (upper[j] - lower[j]));
  }
  return s;
}

}  // namespace squama
