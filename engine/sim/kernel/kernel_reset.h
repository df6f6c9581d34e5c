// The planar kernel's initial state, as engine/sim/initial_state.h builds it
// for Simbody: the project's rest pose and initial velocities, the design,
// servo setpoints and targets at the rest angles, time 0.
#pragma once

#include <vector>

#include "engine/model/project.h"
#include "engine/model/topology.h"
#include "engine/sim/kernel/kernel_state.h"

namespace squama::kernel {

// `orientation`: the design [rad], one per link (checked by the caller).
void reset(const KernelModel& m, const Project& project, const Topology& topology,
           const std::vector<double>& orientation, State& s);

// Puts object k's frame at `position` with `heading`, at rest.
void place_object(const KernelModel& m, int k, Vec2 position, double heading, State& s);

}  // namespace squama::kernel
