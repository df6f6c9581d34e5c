#include "app/gui/gif_writer.h"

#include <gif_lib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>

#include "engine/util/atomic_file.h"
#include "engine/util/check.h"

namespace squama::gui {

namespace {

using Rgb = std::array<int, 3>;

int key15(const std::uint8_t* p) { return ((p[0] >> 3) << 10) | ((p[1] >> 3) << 5) | (p[2] >> 3); }

std::vector<Rgb> build_palette(const std::vector<Image>& frames) {
  std::vector<long long> count(1 << 15, 0);
  std::vector<std::array<long long, 3>> sum(1 << 15, {0, 0, 0});
  for (const Image& f : frames)
    for (size_t i = 0; i < f.rgba.size(); i += 4) {
      int k = key15(&f.rgba[i]);
      ++count[k];
      for (int c = 0; c < 3; ++c) sum[k][c] += f.rgba[i + c];
    }
  std::vector<int> keys;
  for (int k = 0; k < (1 << 15); ++k)
    if (count[k]) keys.push_back(k);
  std::sort(keys.begin(), keys.end(), [&](int a, int b) { return count[a] > count[b]; });
  if (keys.size() > 256) keys.resize(256);
  std::vector<Rgb> palette;
  for (int k : keys) {
    Rgb c;
    for (int ch = 0; ch < 3; ++ch) c[ch] = static_cast<int>(sum[k][ch] / count[k]);
    palette.push_back(c);
  }
  while (palette.size() < 256) palette.push_back({0, 0, 0});  // giflib wants a power of two
  return palette;
}

int nearest(const std::vector<Rgb>& palette, const std::uint8_t* p) {
  int best = 0;
  long best_d = 1L << 40;
  for (size_t i = 0; i < palette.size(); ++i) {
    long d = 0;
    for (int c = 0; c < 3; ++c) d += static_cast<long>(palette[i][c] - p[c]) * (palette[i][c] - p[c]);
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

int append(GifFileType* gif, const GifByteType* data, int size) {
  static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), size);
  return size;
}

void check(int status, const char* what) { SQUAMA_ASSERT(status == GIF_OK, what); }

}  // namespace

std::string encode_gif(const std::vector<Image>& frames, int delay_cs) {
  SQUAMA_ASSERT(!frames.empty(), "a GIF needs at least one frame");
  const int w = frames[0].width, h = frames[0].height;
  std::vector<Rgb> palette = build_palette(frames);
  std::string out;
  int error = 0;
  GifFileType* gif = EGifOpen(&out, append, &error);
  SQUAMA_ASSERT(gif, "giflib opens an in-memory stream");
  std::vector<GifColorType> colors;
  for (const Rgb& c : palette)
    colors.push_back({static_cast<GifByteType>(c[0]), static_cast<GifByteType>(c[1]),
                      static_cast<GifByteType>(c[2])});
  ColorMapObject* map = GifMakeMapObject(256, colors.data());
  EGifSetGifVersion(gif, true);
  check(EGifPutScreenDesc(gif, w, h, 8, 0, map), "GIF screen descriptor");
  const GifByteType loop_app[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
  const GifByteType loop_forever[] = {1, 0, 0};
  check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE), "GIF loop extension");
  check(EGifPutExtensionBlock(gif, sizeof(loop_app), loop_app), "GIF loop extension");
  check(EGifPutExtensionBlock(gif, sizeof(loop_forever), loop_forever), "GIF loop extension");
  check(EGifPutExtensionTrailer(gif), "GIF loop extension");
  std::unordered_map<int, int> cache;
  std::vector<GifPixelType> line(w);
  for (const Image& f : frames) {
    SQUAMA_ASSERT(f.width == w && f.height == h, "GIF frames share one size");
    GraphicsControlBlock gcb{DISPOSE_DO_NOT, false, delay_cs, NO_TRANSPARENT_COLOR};
    GifByteType ext[4];
    size_t n = EGifGCBToExtension(&gcb, ext);
    check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext), "GIF frame delay");
    check(EGifPutImageDesc(gif, 0, 0, w, h, false, nullptr), "GIF image descriptor");
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::uint8_t* p = f.pixel(x, y);
        int k = (p[0] << 16) | (p[1] << 8) | p[2];
        auto it = cache.find(k);
        if (it == cache.end()) it = cache.emplace(k, nearest(palette, p)).first;
        line[x] = static_cast<GifPixelType>(it->second);
      }
      check(EGifPutLine(gif, line.data(), w), "GIF pixels");
    }
  }
  GifFreeMapObject(map);
  check(EGifCloseFile(gif, &error), "GIF close");
  return out;
}

void write_gif(const std::vector<Image>& frames, int delay_cs, const std::filesystem::path& file) {
  write_file_atomic(file, encode_gif(frames, delay_cs));
}

}  // namespace squama::gui
