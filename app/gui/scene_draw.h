// Draws a scene into an ImGui draw list: the one code path behind the GUI's
// panels and `squama render` (offscreen).
#pragma once

#include <imgui.h>

#include "engine/scene/scene.h"
#include "engine/scene/view.h"

namespace squama::gui {

ImU32 to_imgui(scene::Color c);

// Draws `scene` seen through `view`; view pixel (0,0) lands at `origin`
// (screen coordinates of the canvas' top-left corner). Fills the canvas
// (origin, view.width x view.height) with the scene background first.
void draw_scene(ImDrawList& list, const scene::Scene& scene, const scene::View& view, ImVec2 origin);

}  // namespace squama::gui
