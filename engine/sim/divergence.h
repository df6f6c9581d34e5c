// Divergence diagnostics: a state that became non-finite, or a link faster
// than simulation.max_speed, ends the run with a message naming the file, the
// time, the link and what to try. The exception is public (simulator.h);
// check_diverged() is for engine/sim/*.cpp.
#pragma once

#include "engine/util/user_error.h"

namespace SimTK {
class State;
}
namespace squama::kernel {
struct State;
}

namespace squama {

class SimModel;

// A simulation that blew up (non-finite state or runaway speed).
struct SimulationDiverged : UserError {
  using UserError::UserError;
};

// Throws SimulationDiverged when `st` is non-finite or too fast.
void check_diverged(const SimModel& model, const SimTK::State& st);
// The same checks and messages for the planar kernel's state.
void check_diverged(const SimModel& model, kernel::State& st);

}  // namespace squama
