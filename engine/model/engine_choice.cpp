#include "engine/model/engine_choice.h"

#include <fmt/format.h>

#include "engine/model/enum_names.h"
#include "engine/util/user_error.h"

namespace squama {

void choose_engine(Project& p, SimEngine engine) {
  if (engine == SimEngine::automatic) return;
  if (engine == SimEngine::planar_kernel &&
      (p.sim.mode != SimMode::planar || p.sim.integrator != Integrator::implicit_euler))
    throw UserError(fmt::format(
        "engine planar_kernel: {} runs {} mode with integrator {}; the planar kernel steps "
        "planar mode with implicit_euler only (use simbody)",
        p.source_file, name_of(sim_mode_names(), p.sim.mode),
        name_of(integrator_names(), p.sim.integrator)));
  p.sim.engine = engine;
}

}  // namespace squama
