// The co-design problem as a program (an LLM prompt builder, a script) reads
// it: the robot (links with sizes, masses, scale types and their friction
// profiles, joints), the task and the objective. Part of the proposer
// protocol (command_proposer.h).
#pragma once

#include <nlohmann/json.hpp>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama {

nlohmann::json codesign_problem_json(const Project& project, const ScaleLibrary& scales);

}  // namespace squama
