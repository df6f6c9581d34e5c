// The co-design methods (squama codesign --method, [optimizer] method): one
// name table shared by the reader, the loop, the CLI's choices and its help.
// All spend the same budget of training control steps:
//   trust_region   paper Alg. 2: the trust region proposes, one controller is
//                  shared and fine-tuned on every new design (warm start)
//   bo_shared      global BO (GP expected improvement) with the shared controller
//   random_shared  uniform designs with the shared controller
//   command        an external program proposes (the paper's LLM baselines),
//                  the shared controller
//   bo_rl          the paper's BO + RL: BO proposes, every design trains its own
//                  controller from scratch on an equal share of the budget
//   random_rl      the same with uniform designs
//   fixed_rl       the start design only, one controller, the whole budget
//   bodygen_mlp    joint design and control (BodyGen / Transform2Act with the
//                  same MLP): each episode opens with a design stage in which
//                  the policy sets the orientations; one PPO, the whole budget
#pragma once

#include <string>
#include <vector>

namespace squama {

enum class CodesignMethod { trust_region, bo_shared, random_shared, command, bo_rl, random_rl, fixed_rl, bodygen_mlp };

struct CodesignMethodInfo {
  CodesignMethod method;
  const char* name;
  const char* proposer;  // design_method.h name ("trust_region", "bo", "random"), "command" or "" (none)
  bool shared;           // one controller carried from design to design
  const char* help;
};

const std::vector<CodesignMethodInfo>& codesign_methods();
// "trust_region, bo_shared, ..." for help and error texts.
std::string codesign_method_names();
// The method of `name` ("fixed" is accepted for fixed_rl). Throws UserError
// prefixed by `where` (e.g. "--method") for an unknown name.
const CodesignMethodInfo& codesign_method(const std::string& name, const std::string& where);

}  // namespace squama
