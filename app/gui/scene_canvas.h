// An ImGui widget showing a scene with pan (drag) and zoom (mouse wheel at
// the cursor); double-click refits. Uses draw_scene like offscreen rendering.
#pragma once

#include <imgui.h>

#include "engine/scene/scene.h"
#include "engine/scene/view.h"

namespace squama::gui {

struct CanvasState {
  scene::View view;
  bool user_moved = false;  // keep the user's pan/zoom until a double-click
  ImVec2 size{0, 0};
};

// Fills the available region (or `size` when positive).
void scene_canvas(const char* id, const scene::Scene& scene, CanvasState& state, ImVec2 size = {0, 0});

}  // namespace squama::gui
