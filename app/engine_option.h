// --engine planar_kernel|simbody on every command that simulates: which
// engine steps the project, over its [simulation] engine. The project as run
// (a run folder's project.toml) records the choice.
#pragma once

#include <fmt/format.h>

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "engine/model/enum_names.h"
#include "engine/model/project.h"
#include "engine/util/user_error.h"

namespace squama::app {

inline void add_engine_option(CLI::App* cmd, std::string& engine) {
  cmd->add_option("--engine", engine,
                  "Simulation engine: planar_kernel (planar mode, implicit_euler) or simbody "
                  "(default: the project's [simulation] engine)")
      ->check(CLI::IsMember({"planar_kernel", "simbody"}));
}

// Applies a given --engine to `p` (read from p.source_file); "" keeps the project's.
inline void apply_engine_option(const std::string& engine, Project& p) {
  if (engine.empty()) return;
  const SimEngine e = value_of(sim_engine_names(), engine, SimEngine::simbody);
  if (e == SimEngine::planar_kernel &&
      (p.sim.mode != SimMode::planar || p.sim.integrator != Integrator::implicit_euler))
    throw UserError(fmt::format(
        "--engine planar_kernel: {} runs {} mode with integrator {}; the planar kernel steps "
        "planar mode with implicit_euler only (use --engine simbody)",
        p.source_file, name_of(sim_mode_names(), p.sim.mode),
        name_of(integrator_names(), p.sim.integrator)));
  p.sim.engine = e;
}

}  // namespace squama::app

namespace squama {
struct NavigationProblem;
class ScaleLibrary;
}  // namespace squama

namespace squama::app {

// load_navigation_problem (engine/problem/navigation_problem.h) with a given
// --engine applied before the simulation model is built.
NavigationProblem load_problem(const std::string& project_file, const std::string& design_file,
                               const std::string& engine, const ScaleLibrary& scales);

// The same problem on Simbody, for the engine cross-check of a run on another
// engine; null when `problem` already runs on Simbody.
std::unique_ptr<NavigationProblem> reference_problem(const NavigationProblem& problem,
                                                     const ScaleLibrary& scales);

}  // namespace squama::app
