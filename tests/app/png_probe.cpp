#include "png_probe.h"

#include <stb_image.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

namespace squama::test {

bool Png::near_if(Vec2 c, int radius, const std::function<bool(int, int, int)>& match) const {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      int x = static_cast<int>(std::lround(c.x)) + dx, y = static_cast<int>(std::lround(c.y)) + dy;
      if (x < 0 || y < 0 || x >= width || y >= height) continue;
      const unsigned char* p = at(x, y);
      if (match(p[0], p[1], p[2])) return true;
    }
  return false;
}

bool Png::near(Vec2 c, scene::Color col, int radius, int tolerance) const {
  return near_if(c, radius, [&](int r, int g, int b) {
    return std::abs(r - col.r) + std::abs(g - col.g) + std::abs(b - col.b) <= tolerance;
  });
}

size_t Png::distinct_colours() const {
  std::set<unsigned> seen;
  for (int i = 0; i < width * height; ++i) {
    const unsigned char* p = data.get() + 4 * i;
    seen.insert((p[0] << 16) | (p[1] << 8) | p[2]);
  }
  return seen.size();
}

Png load_png(const std::filesystem::path& file) {
  Png png;
  int channels = 0;
  png.data = {stbi_load(file.c_str(), &png.width, &png.height, &channels, 4), stbi_image_free};
  REQUIRE(png.data);
  return png;
}

}  // namespace squama::test
