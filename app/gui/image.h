// An RGBA8 image, rows top to bottom, and its PNG encoding (stb_image_write).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace squama::gui {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4

  const std::uint8_t* pixel(int x, int y) const { return &rgba[4 * (static_cast<size_t>(y) * width + x)]; }
};

std::string encode_png(const Image& image);
// Writes a PNG atomically; UserError naming the path on failure.
void write_png(const Image& image, const std::filesystem::path& file);

}  // namespace squama::gui
