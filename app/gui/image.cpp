#include "app/gui/image.h"

#include <stb_image_write.h>

#include "engine/util/atomic_file.h"
#include "engine/util/check.h"

namespace squama::gui {

namespace {

void append(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
}

}  // namespace

std::string encode_png(const Image& image) {
  SQUAMA_ASSERT(image.rgba.size() == static_cast<size_t>(image.width) * image.height * 4,
                "RGBA buffer matches the image size");
  std::string out;
  int ok = stbi_write_png_to_func(append, &out, image.width, image.height, 4, image.rgba.data(),
                                  image.width * 4);
  SQUAMA_ASSERT(ok != 0, "stb_image_write encodes the image");
  return out;
}

void write_png(const Image& image, const std::filesystem::path& file) {
  write_file_atomic(file, encode_png(image));
}

}  // namespace squama::gui
