// The servo map of a project: one LX-16A calibration per joint, in joint order,
// from [[joint]] servo_id, servo_direction, servo_offset, rest_angle_deg, limits_deg.
#pragma once

#include <vector>

#include "engine/deploy/lx16a_protocol.h"
#include "engine/model/project.h"

namespace squama {

// Throws UserError when a joint's limits leave no servo position in 0..1000.
std::vector<lx16a::ServoCalibration> servo_map(const Project& project);

}  // namespace squama
