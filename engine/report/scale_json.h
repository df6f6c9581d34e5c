// The scale library as JSON (for `squama scales --json` and the GUI).
#pragma once

#include <nlohmann/json.hpp>

#include "engine/scale/scale_library.h"

namespace squama {

nlohmann::json scale_json(const ScaleType& scale);
nlohmann::json scale_library_json(const ScaleLibrary& scales);

}  // namespace squama
