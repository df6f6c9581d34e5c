// The shipped scale library, loaded once per test executable.
#pragma once

#include "engine/scale/scale_library.h"
#include "test_paths.h"

namespace squama::test {

inline const ScaleLibrary& shipped_scales() {
  static const ScaleLibrary lib = ScaleLibrary::load(scales_dir());
  return lib;
}

}  // namespace squama::test
