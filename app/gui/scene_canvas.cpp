#include "app/gui/scene_canvas.h"

#include <cmath>

#include "app/gui/scene_draw.h"

namespace squama::gui {

void scene_canvas(const char* id, const scene::Scene& s, CanvasState& state, ImVec2 size) {
  ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0) size.x = std::max(avail.x, 50.0f);
  if (size.y <= 0) size.y = std::max(avail.y, 50.0f);
  ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  bool resized = size.x != state.size.x || size.y != state.size.y;
  state.size = size;
  if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) state.user_moved = false;
  if (!state.user_moved || resized) {
    if (!state.user_moved) state.view = scene::fit_view(s, size.x, size.y);
    state.view.width = size.x;
    state.view.height = size.y;
  }
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive() && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    state.view.pan({io.MouseDelta.x, io.MouseDelta.y});
    state.user_moved = true;
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0) {
    Vec2 at{io.MousePos.x - origin.x, io.MousePos.y - origin.y};
    state.view.zoom_at(at, std::pow(1.15, io.MouseWheel));
    state.user_moved = true;
  }
  draw_scene(*ImGui::GetWindowDrawList(), s, state.view, origin);
}

}  // namespace squama::gui
