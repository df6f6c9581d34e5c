// Animated GIF encoding (giflib) of equally sized frames, looping forever.
// One palette for the whole animation: the 255 most frequent colours
// (quantised to 5 bits per channel), every pixel mapped to the nearest —
// exact for squama's flat-coloured pictures, close for anti-aliased edges.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/gui/image.h"

namespace squama::gui {

// `delay_cs`: time per frame in hundredths of a second.
std::string encode_gif(const std::vector<Image>& frames, int delay_cs);
void write_gif(const std::vector<Image>& frames, int delay_cs, const std::filesystem::path& file);

}  // namespace squama::gui
