// A design proposer that asks an external program (the paper's LLM
// baselines: a prompt with the problem context, a design back). Each
// propose() runs `command` through /bin/sh in `work_dir`, writes the problem
// as JSON to its stdin and reads one design as JSON from its stdout:
//
//   stdin  {"format": "squama-proposer-1", "round": r,
//           "problem": {...the robot, friction profiles, task (codesign_problem_json)...},
//           "free_links": ["head", ...],
//           "history": [{"orientation_deg": [free links...], "score": s}, ...],  latest scores
//           "best": {"orientation_deg": [...], "score": s} | null,
//           "answer": "one JSON object {\"orientation_deg\": [one angle per free link]}"}
//   stdout {"orientation_deg": [d_0, ...]}   degrees, one per free link, finite, |d| <= 3600
//
// A run that times out, exits non-zero, prints no JSON or a design of the
// wrong count, type or range is retried up to `retries` more times; then
// propose() throws UserError naming the program, the round and what was
// wrong. Every exchange is kept in work_dir/round_<r>.json (request, answer,
// stderr, verdict); squama writes nothing else for it, and only there.
// Its answers are not a function of a seed: the co-design loop replays the
// recorded designs on --resume instead of asking again (replayable() false).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/design/design_method.h"

namespace squama {

struct CommandProposerSettings {
  std::string command;
  std::string work_dir;   // the program's working directory and its exchange log
  double timeout_s = 120.0;
  int retries = 2;
  nlohmann::json problem;  // codesign_problem_json
  std::vector<std::string> free_links;
};

std::unique_ptr<DesignMethod> make_command_proposer(const CommandProposerSettings& settings);

// Checks one answer; returns the design [rad, wrapped] or throws UserError
// with what is wrong (no file: the caller names the program).
DesignVector parse_proposer_answer(const std::string& stdout_text, int free_links);

}  // namespace squama
