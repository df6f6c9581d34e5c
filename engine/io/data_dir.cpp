#include "engine/io/data_dir.h"

#include <cstdlib>

namespace squama {

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("SQUAMA_DATA_DIR"); env && *env) return env;
  return SQUAMA_DEFAULT_DATA_DIR;
}

std::filesystem::path default_scales_dir() {
  if (const char* env = std::getenv("SQUAMA_SCALES_DIR"); env && *env) return env;
  return data_dir() / "scales";
}

std::filesystem::path scales_dir_or_default(const std::string& chosen) {
  return chosen.empty() ? default_scales_dir() : std::filesystem::path(chosen);
}

}  // namespace squama
