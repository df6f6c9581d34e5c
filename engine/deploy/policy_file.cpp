#include "engine/deploy/policy_file.h"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "engine/io/json_file.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

using nlohmann::json;

namespace {

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw_user_error(file, 0, field, msg);
  }
  const json& member(const json& obj, const std::string& key, const std::string& where) const {
    if (!obj.is_object() || !obj.contains(key)) fail(where + key, "missing");
    return obj[key];
  }
  double number(const json& v, const std::string& field) const {
    if (!v.is_number()) fail(field, fmt::format("must be a number (got {})", v.dump()));
    double d = v.get<double>();
    if (!std::isfinite(d)) fail(field, "must be finite");
    return d;
  }
  std::vector<double> numbers(const json& v, const std::string& field, size_t size) const {
    if (!v.is_array()) fail(field, "must be an array of numbers");
    if (v.size() != size) fail(field, fmt::format("has {} values, expected {}", v.size(), size));
    std::vector<double> out;
    for (size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i], fmt::format("{}[{}]", field, i)));
    return out;
  }
};

}  // namespace

PolicyFile read_policy_file(const std::string& file, int obs_size, int action_size) {
  PolicyFile out;
  out.content = read_file(file);
  json doc = parse_json_text(file, out.content);
  Reader r{file};
  const json& format = r.member(doc, "format", "");
  if (format != "squama-policy-1")
    r.fail("format", fmt::format("must be \"squama-policy-1\" (got {})", format.dump()));
  const json& obs = r.member(doc, "observation", "");
  r.numbers(r.member(obs, "mean", "observation."), "observation.mean", size_t(obs_size));
  for (double v : r.numbers(r.member(obs, "var", "observation."), "observation.var", size_t(obs_size)))
    if (v < 0) r.fail("observation.var", "variances must be >= 0");
  if (r.number(r.member(obs, "clip", "observation."), "observation.clip") <= 0)
    r.fail("observation.clip", "must be > 0");
  if (obs.contains("epsilon") && r.number(obs["epsilon"], "observation.epsilon") < 0)
    r.fail("observation.epsilon", "must be >= 0");
  if (obs.contains("fixed"))
    for (double v : r.numbers(obs["fixed"], "observation.fixed", size_t(obs_size)))
      if (v != 0.0 && v != 1.0) r.fail("observation.fixed", "entries must be 0 or 1");
  const json& layers = r.member(doc, "layers", "");
  if (!layers.is_array() || layers.empty()) r.fail("layers", "must be a non-empty array");
  json sizes = json::array({obs_size});
  json activations = json::array();
  size_t in = size_t(obs_size);
  for (size_t l = 0; l < layers.size(); ++l) {
    std::string where = fmt::format("layers[{}].", l);
    const json& w = r.member(layers[l], "weights", where);
    if (!w.is_array() || w.empty()) r.fail(where + "weights", "must be a non-empty array of rows");
    for (size_t o = 0; o < w.size(); ++o) r.numbers(w[o], fmt::format("{}weights[{}]", where, o), in);
    r.numbers(r.member(layers[l], "bias", where), where + "bias", w.size());
    const json& act = r.member(layers[l], "activation", where);
    if (act != "tanh" && act != "linear")
      r.fail(where + "activation", fmt::format("must be \"tanh\" or \"linear\" (got {})", act.dump()));
    in = w.size();
    sizes.push_back(in);
    activations.push_back(act);
  }
  if (in != size_t(action_size))
    r.fail("layers", fmt::format("the last layer has {} outputs; the robot has {} joints", in, action_size));
  const json& action = r.member(doc, "action", "");
  r.numbers(r.member(action, "scale", "action."), "action.scale", size_t(action_size));
  r.numbers(r.member(action, "offset", "action."), "action.offset", size_t(action_size));
  if (action.contains("clip") && r.number(action["clip"], "action.clip") <= 0)
    r.fail("action.clip", "must be > 0");
  out.summary = {{"file", "policy.json"}, {"source", file}, {"layer_sizes", sizes},
                 {"activations", activations}};
  return out;
}

}  // namespace squama
