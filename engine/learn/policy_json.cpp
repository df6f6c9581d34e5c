#include "engine/learn/policy_json.h"

#include <fmt/format.h>

#include <cmath>

#include "engine/io/json_file.h"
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

std::vector<int> layer_sizes(const std::string& file, const json& layers,
                             const std::string& where) {
  if (!layers.is_array() || layers.empty())
    throw_user_error(file, 0, where, "must be a non-empty array");
  std::vector<int> sizes;
  for (size_t l = 0; l < layers.size(); ++l) {
    const json& w = layers[l].at("weights");
    if (!w.is_array() || w.empty() || !w[0].is_array() || w[0].empty() || w.size() > 65536 || w[0].size() > 65536)
      throw_user_error(file, 0, fmt::format("{}[{}].weights", where, l),
                       "must be a non-empty array of non-empty rows (at most 65536 x 65536)");
    // Every row as long as the first, every entry a finite number (a short
    // or empty row would be read past its end).
    for (size_t o = 0; o < w.size(); ++o) {
      const std::string at = fmt::format("{}[{}].weights[{}]", where, l, o);
      if (!w[o].is_array() || w[o].size() != w[0].size())
        throw_user_error(file, 0, at, fmt::format("must be an array of {} numbers, like row 0", w[0].size()));
      for (const json& v : w[o])
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          throw_user_error(file, 0, at, fmt::format("must hold finite numbers (found {})", v.dump()));
    }
    const json& b = layers[l].at("bias");
    if (!b.is_array() || b.size() != w.size())
      throw_user_error(file, 0, fmt::format("{}[{}].bias", where, l),
                       fmt::format("must be an array of {} numbers (one per row)", w.size()));
    for (const json& v : b)
      if (!v.is_number() || !std::isfinite(v.get<double>()))
        throw_user_error(file, 0, fmt::format("{}[{}].bias", where, l),
                         fmt::format("must hold finite numbers (found {})", v.dump()));
    if (l == 0)
      sizes.push_back(int(w[0].size()));
    else if (int(w[0].size()) != sizes.back())
      throw_user_error(file, 0, fmt::format("{}[{}].weights", where, l),
                       fmt::format("rows have {} inputs, the previous layer has {} outputs",
                                   w[0].size(), sizes.back()));
    const bool last = l + 1 == layers.size();
    if (layers[l].value("activation", "") != (last ? "linear" : "tanh"))
      throw_user_error(
          file, 0, fmt::format("{}[{}].activation", where, l),
          last ? "squama policies end with a linear layer" : "hidden layers must be tanh");
    sizes.push_back(int(w.size()));
  }
  return sizes;
}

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
  try {
    if (doc.value("format", "") != "squama-policy-1")
      throw_user_error(file, 0, "format", "must be \"squama-policy-1\"");
    std::vector<int> sizes = layer_sizes(file, doc.at("layers"), "layers");
    std::vector<int> hidden(sizes.begin() + 1, sizes.end() - 1);
    Policy out;
    out.ac = make_actor_critic(sizes.front(), sizes.back(), hidden);
    read_layers(doc["layers"], out.ac.actor, out.ac.params.data());
    if (doc.contains("log_std"))
      for (int j = 0; j < out.ac.actions(); ++j)
        out.ac.params[out.ac.log_std_off + j] = doc["log_std"].at(j).get<double>();
    if (doc.contains("critic")) {
      std::vector<int> cs = layer_sizes(file, doc["critic"].at("layers"), "critic.layers");
      if (cs != std::vector<int>(out.ac.critic.sizes))
        throw_user_error(file, 0, "critic.layers",
                         "must mirror the actor's hidden sizes with one output");
      read_layers(doc["critic"]["layers"], out.ac.critic, out.ac.params.data());
    }
    const json& obs = doc.at("observation");
    const int no = out.ac.observations();
    out.obs_norm.stats = RunningMeanStd(no);
    if (int(obs.at("mean").size()) != no || int(obs.at("var").size()) != no)
      throw_user_error(file, 0, "observation", fmt::format("mean and var need {} values", no));
    for (int i = 0; i < no; ++i) {
      out.obs_norm.stats.mean[i] = obs["mean"][i].get<double>();
      out.obs_norm.stats.var[i] = obs["var"][i].get<double>();
      if (!std::isfinite(out.obs_norm.stats.mean[i]))
        throw_user_error(file, 0, fmt::format("observation.mean[{}]", i), "must be finite");
      if (!(out.obs_norm.stats.var[i] >= 0.0) || !std::isfinite(out.obs_norm.stats.var[i]))
        throw_user_error(file, 0, fmt::format("observation.var[{}]", i),
                         fmt::format("must be a finite variance >= 0 (got {})", out.obs_norm.stats.var[i]));
    }
    out.obs_norm.stats.count = obs.value("count", 1.0);
    out.obs_norm.clip = obs.at("clip").get<double>();
    out.obs_norm.epsilon = obs.value("epsilon", 1e-8);
    if (!(out.obs_norm.clip > 0) || !std::isfinite(out.obs_norm.clip))
      throw_user_error(file, 0, "observation.clip", "must be a finite number > 0");
    if (!(out.obs_norm.epsilon >= 0) || !std::isfinite(out.obs_norm.epsilon))
      throw_user_error(file, 0, "observation.epsilon", "must be a finite number >= 0");
    if (obs.contains("fixed")) {
      const json& f = obs["fixed"];
      if (!f.is_array() || int(f.size()) != no)
        throw_user_error(file, 0, "observation.fixed", fmt::format("must be an array of {} values 0 or 1", no));
      out.obs_norm.fixed.assign(static_cast<size_t>(no), 0);
      for (int i = 0; i < no; ++i) {
        if (!f[i].is_number_integer() || (f[i].get<int>() != 0 && f[i].get<int>() != 1))
          throw_user_error(file, 0, fmt::format("observation.fixed[{}]", i), "must be 0 or 1");
        out.obs_norm.fixed[static_cast<size_t>(i)] = static_cast<unsigned char>(f[i].get<int>());
      }
    }
    out.action.scale = doc.at("action").at("scale").get<std::vector<double>>();
    out.action.offset = doc.at("action").at("offset").get<std::vector<double>>();
    if (int(out.action.scale.size()) != out.ac.actions() ||
        int(out.action.offset.size()) != out.ac.actions())
      throw_user_error(file, 0, "action",
                       fmt::format("scale and offset need {} values", out.ac.actions()));
    for (int j = 0; j < out.ac.actions(); ++j)
      if (!std::isfinite(out.action.scale[j]) || !std::isfinite(out.action.offset[j]) ||
          !std::isfinite(out.ac.params[out.ac.log_std_off + j]))
        throw_user_error(file, 0, "action", "scale, offset and log_std must be finite");
    return out;
  } catch (const json::exception& e) {
    throw_user_error(file, 0, "policy", e.what());
  }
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
