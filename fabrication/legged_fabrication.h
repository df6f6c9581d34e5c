// fabricate() for a robot whose boards hang under one body on legs
// (leg_plan.h): the same outputs as for links side by side (fabricate.h),
// from other parts.
#pragma once

#include <vector>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"
#include "fabrication/chassis_params.h"
#include "fabrication/fabricate.h"

namespace squama::fab {

FabricationResult fabricate_legged(const Project& project, const ScaleLibrary& scales,
                                   const std::vector<double>& orientation,
                                   const ChassisParams& params);

}  // namespace squama::fab
