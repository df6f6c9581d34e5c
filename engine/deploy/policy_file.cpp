#include "engine/deploy/policy_file.h"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "engine/io/json_file.h"
#include "engine/io/json_reader.h"
#include "engine/learn/policy_json.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

using nlohmann::json;

PolicyFile read_policy_file(const std::string& file, int obs_size, int action_size) {
  PolicyFile out;
  out.content = read_file(file);
  const json doc = parse_json_text(file, out.content);
  // The one policy reader (learn/policy_json.h): shapes, sizes, finiteness.
  const Policy policy = read_policy_json(file, doc);
  const JsonReader in(file, doc);
  if (policy.ac.observations() != obs_size)
    in["layers"][0]["weights"].error(fmt::format(
        "rows have {} inputs; this project's observation has {} entries (task/observation_layout.h)",
        policy.ac.observations(), obs_size));
  if (policy.ac.actions() != action_size)
    in["layers"].error(fmt::format("the last layer has {} outputs; the robot has {} joints", policy.ac.actions(),
                                   action_size));
  if (in["action"].has("clip") && !(in["action"]["clip"].number() > 0)) in["action"]["clip"].fail("a number > 0");
  json sizes = json::array(), activations = json::array();
  for (int s : policy.ac.actor.sizes) sizes.push_back(s);
  for (size_t l = 0; l < doc["layers"].size(); ++l) activations.push_back(doc["layers"][l]["activation"]);
  out.summary = {{"file", "policy.json"}, {"source", file}, {"layer_sizes", sizes}, {"activations", activations}};
  return out;
}

}  // namespace squama
