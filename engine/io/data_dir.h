// Where the shipped data (scales/, meshes/, projects/) lives: $SQUAMA_DATA_DIR
// when set, otherwise the source tree squama was built from.
#pragma once

#include <filesystem>
#include <string>

namespace squama {

std::filesystem::path data_dir();
std::filesystem::path default_scales_dir();  // data_dir()/scales or $SQUAMA_SCALES_DIR
// `chosen` when non-empty (a --scales option), otherwise default_scales_dir().
std::filesystem::path scales_dir_or_default(const std::string& chosen);

}  // namespace squama
