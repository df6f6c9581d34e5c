#include "engine/model/codesign_method.h"

#include <fmt/format.h>

#include "engine/util/user_error.h"

namespace squama {

const std::vector<CodesignMethodInfo>& codesign_methods() {
  static const std::vector<CodesignMethodInfo> table = {
      {CodesignMethod::trust_region, "trust_region", "trust_region", true,
       "paper Alg. 2: trust-region proposals, one warm-started controller"},
      {CodesignMethod::bo_shared, "bo_shared", "bo", true, "global BO proposals, one warm-started controller"},
      {CodesignMethod::random_shared, "random_shared", "random", true, "uniform designs, one warm-started controller"},
      {CodesignMethod::command, "command", "command", true,
       "an external program proposes ([optimizer] external_command), one warm-started controller"},
      {CodesignMethod::bo_rl, "bo_rl", "bo", false,
       "paper's BO + RL: global BO proposals, a controller per design from scratch"},
      {CodesignMethod::random_rl, "random_rl", "random", false, "uniform designs, a controller per design from scratch"},
      {CodesignMethod::fixed_rl, "fixed_rl", "", true, "the start design only, one controller, the whole budget"},
      {CodesignMethod::bodygen_mlp, "bodygen_mlp", "", true,
       "joint design and control (BodyGen-MLP): a design stage opens every episode, one PPO, the whole budget"},
  };
  return table;
}

std::string codesign_method_names() {
  std::string out;
  for (const CodesignMethodInfo& m : codesign_methods()) out += (out.empty() ? "" : ", ") + std::string(m.name);
  return out;
}

const CodesignMethodInfo& codesign_method(const std::string& name, const std::string& where) {
  const std::string n = name == "fixed" ? "fixed_rl" : name;
  for (const CodesignMethodInfo& m : codesign_methods())
    if (n == m.name) return m;
  if (name == "bo" || name == "random")
    throw UserError(fmt::format("{}: '{}' is ambiguous in co-design: {}_rl (a controller per design, trained from "
                                "scratch) or {}_shared (one controller carried from design to design)",
                                where, name, name, name));
  throw UserError(fmt::format("{}: unknown co-design method '{}' (methods: {})", where, name, codesign_method_names()));
}

}  // namespace squama
