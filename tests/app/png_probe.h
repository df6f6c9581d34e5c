// Reading rendered PNGs back in the app tests: colours near a pixel,
// colour counts.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>

#include "engine/scene/scene.h"
#include "engine/util/vec2.h"

namespace squama::test {

struct Png {
  int width = 0, height = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> data{nullptr, nullptr};
  const unsigned char* at(int x, int y) const { return data.get() + 4 * (static_cast<size_t>(y) * width + x); }
  // A pixel within `radius` of `at` whose RGB is within `tolerance` (L1) of `c`.
  bool near(Vec2 at, scene::Color c, int radius = 3, int tolerance = 40) const;
  // A pixel within `radius` of `at` for which `match(r, g, b)` holds.
  bool near_if(Vec2 at, int radius, const std::function<bool(int, int, int)>& match) const;
  size_t distinct_colours() const;
};

// REQUIREs that the file decodes.
Png load_png(const std::filesystem::path& file);

}  // namespace squama::test
