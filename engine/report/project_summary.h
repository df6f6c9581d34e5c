// Human-readable summaries printed by `squama check` and `squama scales`.
#pragma once

#include <string>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama {

// Links, joints, DOFs, masses, total length, scale per link with its orientation.
std::string project_summary(const Project& project, const ScaleLibrary& scales);

// Every scale type with its raw and effective 8-point profile.
std::string scale_table(const ScaleLibrary& scales);

}  // namespace squama
