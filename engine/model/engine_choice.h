// Picking the engine of a project in memory (a command's --engine, a
// benchmark's engine list): the one check every caller shares.
#pragma once

#include "engine/model/project.h"

namespace squama {

// Sets p.sim.engine (automatic leaves the project's). Throws UserError naming
// p.source_file when the planar kernel cannot step it (contact mode or
// rosenbrock2).
void choose_engine(Project& p, SimEngine engine);

}  // namespace squama
