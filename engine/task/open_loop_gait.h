// Open-loop gaits: a periodic reference angle per joint (paper Sec. 8.2 uses a
// +-90 deg square wave at 2 Hz). Joints without a wave hold their rest angle.
#pragma once

#include <vector>

#include "engine/model/project.h"

namespace squama {

// Reference of one wave at time t [s], relative to the joint's rest angle [rad]:
// offset + amplitude * w(2 pi f t + phase), w = sin or sign(sin) (square; +1 at 0).
double wave_value(const GaitWave& wave, double t);

// Reference angles [rad] of every joint at time t, clamped to the joint limits.
// `out` must have one entry per joint.
void gait_references(const Project& project, double t, std::vector<double>& out);

}  // namespace squama
