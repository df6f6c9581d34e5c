// The shipped scale library, loaded once per test executable.
#pragma once

#include "engine/parsing/project_reader.h"
#include "engine/scale/scale_library.h"
#include "test_paths.h"

namespace squama::test {

inline const ScaleLibrary& shipped_scales() {
  static const ScaleLibrary lib = ScaleLibrary::load(scales_dir());
  return lib;
}

// projects/<name>, read against the shipped scales.
inline Project shipped_project(const std::string& name) {
  return read_project(project_path(name).string(), shipped_scales());
}

}  // namespace squama::test
