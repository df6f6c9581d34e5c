// The colours of squama's pictures, shared by scene builders and by the
// tests that look for them in rendered images.
#pragma once

#include "engine/scene/scene.h"

namespace squama::scene::palette {

inline constexpr Color ink{40, 40, 48, 255};
inline constexpr Color grid{205, 205, 200, 255};
inline constexpr Color faint_text{110, 110, 120, 255};
inline constexpr Color link_fill{70, 130, 200, 255};
inline constexpr Color link_outline{25, 55, 100, 255};
inline constexpr Color joint{230, 120, 30, 255};
inline constexpr Color scale_axis{250, 240, 90, 255};
inline constexpr Color trace{150, 150, 160, 255};
inline constexpr Color target{40, 170, 80, 255};
inline constexpr Color force{210, 40, 40, 255};
inline constexpr Color raw_profile{220, 50, 50, 255};
inline constexpr Color effective_profile{30, 150, 70, 255};
inline constexpr Color limit_set{60, 90, 210, 255};
inline constexpr Color limit_set_fill{60, 90, 210, 40};
inline constexpr Color node_fill{70, 130, 200, 255};
inline constexpr Color chassis{235, 150, 60, 255};
inline constexpr Color scale_part{170, 175, 185, 255};
inline constexpr Color servo{70, 70, 80, 255};
inline constexpr Color panel{215, 212, 200, 255};
inline constexpr Color link_body{120, 150, 195, 255};
inline constexpr Color horn_adapter{70, 170, 140, 255};
inline constexpr Color obstacle_fill{150, 140, 125, 255};
inline constexpr Color obstacle_outline{90, 80, 70, 255};
inline constexpr Color object_fill{225, 185, 70, 255};
inline constexpr Color object_outline{140, 100, 20, 255};
inline constexpr Color route{150, 60, 170, 255};
inline constexpr Color terrain{236, 240, 246, 255};  // snow

// Distinct line colours for charts with several series.
Color series(int i);

}  // namespace squama::scene::palette
