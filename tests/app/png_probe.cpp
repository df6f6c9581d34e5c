#include "png_probe.h"

#include <stb_image.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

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

size_t Gif::changed_pixels(size_t a, size_t b) const {
  size_t n = 0;
  for (int i = 0; i < width * height; ++i) {
    const unsigned char* p = frames[a].data.get() + 4 * i;
    const unsigned char* q = frames[b].data.get() + 4 * i;
    if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30) ++n;
  }
  return n;
}

Gif load_gif(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  REQUIRE(in);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Gif gif;
  int* delays = nullptr;
  int count = 0, channels = 0;
  unsigned char* all = stbi_load_gif_from_memory(
      reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<int>(bytes.size()), &delays,
      &gif.width, &gif.height, &count, &channels, 4);
  REQUIRE(all);
  const size_t frame_bytes = 4 * static_cast<size_t>(gif.width) * static_cast<size_t>(gif.height);
  for (int f = 0; f < count; ++f) {
    Png png;
    png.width = gif.width;
    png.height = gif.height;
    png.data = {static_cast<unsigned char*>(std::malloc(frame_bytes)), std::free};
    std::memcpy(png.data.get(), all + f * frame_bytes, frame_bytes);
    gif.frames.push_back(std::move(png));
    gif.delays_ms.push_back(delays ? delays[f] : 0);
  }
  stbi_image_free(all);
  stbi_image_free(delays);
  return gif;
}

}  // namespace squama::test
