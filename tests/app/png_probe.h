// Reading rendered PNGs and GIFs back in the app tests: colours near a
// pixel, colour counts, the frames of an animation.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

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

// An animated GIF decoded by stb_image (not the giflib that wrote it): every
// frame composited to RGBA, and each frame's delay [ms].
struct Gif {
  int width = 0, height = 0;
  std::vector<Png> frames;
  std::vector<int> delays_ms;
  // Pixels whose RGB differs (L1 > 30) between frames a and b.
  size_t changed_pixels(size_t a, size_t b) const;
};
Gif load_gif(const std::filesystem::path& file);

}  // namespace squama::test
