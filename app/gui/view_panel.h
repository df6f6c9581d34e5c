// A view panel: the scene `build` makes in a pan/zoom canvas, or the reason
// it cannot be built (a UserError's message) in its place.
#pragma once

#include <imgui.h>

#include "app/gui/scene_canvas.h"
#include "engine/util/user_error.h"

namespace squama::gui {

template <class Build>
void view_panel(const char* id, CanvasState& canvas, Build build) {
  try {
    scene::Scene s = build();
    ImGui::TextDisabled("drag: pan, wheel: zoom, double-click: fit");
    scene_canvas(id, s, canvas);
  } catch (const UserError& e) {
    ImGui::TextWrapped("cannot draw this view: %s", e.what());
  }
}

}  // namespace squama::gui
