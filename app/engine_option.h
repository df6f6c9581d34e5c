// --engine planar_kernel|simbody on every command that simulates: which
// engine steps the project, over its [simulation] engine. The project as run
// (a run folder's project.toml) records the choice.
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "engine/model/engine_choice.h"
#include "engine/model/enum_names.h"
#include "engine/model/project.h"

namespace squama::app {

inline void add_engine_option(CLI::App* cmd, std::string& engine) {
  cmd->add_option("--engine", engine,
                  "Simulation engine: planar_kernel (planar mode, implicit_euler) or simbody "
                  "(default: the project's [simulation] engine)")
      ->check(CLI::IsMember({"planar_kernel", "simbody"}));
}

// --engine's value: "" is automatic (the project's own).
inline SimEngine engine_option(const std::string& engine) {
  return engine.empty() ? SimEngine::automatic
                        : value_of(sim_engine_names(), engine, SimEngine::simbody);
}

// Applies a given --engine to `p` (model/engine_choice.h); "" keeps the project's.
inline void apply_engine_option(const std::string& engine, Project& p) {
  choose_engine(p, engine_option(engine));
}

}  // namespace squama::app

namespace squama {
struct NavigationProblem;
class ScaleLibrary;
}  // namespace squama

namespace squama::app {

// The same problem on Simbody, for the engine cross-check of a run on another
// engine; null when `problem` already runs on Simbody.
std::unique_ptr<NavigationProblem> reference_problem(const NavigationProblem& problem,
                                                     const ScaleLibrary& scales);

}  // namespace squama::app
