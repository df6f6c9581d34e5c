// Initial conditions: the work space a model needs, and the state a run
// starts from (the design, rest joint angles, the project's initial pose and
// velocities, servo setpoints at rest). Simbody side: engine/sim/*.cpp only.
#pragma once

#include <vector>

#include "engine/sim/sim_state.h"

namespace squama {

// Sizes every work array of `s` for `model` (once, before the first reset).
void allocate_workspace(const SimModel& model, SimState& s);

// A fresh copy of the model's default state with the scale orientation d_i
// [rad] of every link, time 0, the project's initial state and the servo
// setpoints and targets at the rest angles: nothing of an earlier run
// survives. Throws UserError for a wrong count or a non-finite orientation.
void set_initial_state(const SimModel& model, const std::vector<double>& orientation, SimState& s);

// Throws UserError for a design with the wrong count or a non-finite
// orientation (either engine's reset checks it).
void check_design(const SimModel& model, const std::vector<double>& orientation);

// Puts [[world.object]] k's frame at `position` [m] with `heading` [rad], at
// rest (after set_initial_state, before the first step).
void place_object(const SimModel& model, int k, Vec2 position, double heading, SimState& s);

}  // namespace squama
