#include "app/gui/orbit_canvas.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app/gui/scene_draw.h"
#include "engine/scene/view.h"

namespace squama::gui {

void orbit_canvas(const char* id, OrbitState& state,
                  const std::function<scene::Scene(const scene::OrbitCamera&)>& build) {
  ImVec2 size = ImGui::GetContentRegionAvail();
  size = {std::max(size.x, 50.0f), std::max(size.y, 50.0f)};
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  const ImGuiIO& io = ImGui::GetIO();
  scene::OrbitCamera& cam = state.camera;
  if (ImGui::IsItemActive()) {
    cam.yaw -= 0.01 * io.MouseDelta.x;
    cam.pitch = std::clamp(cam.pitch + 0.01 * io.MouseDelta.y, -1.5, 1.5);
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0)
    state.zoom = std::clamp(state.zoom * std::pow(1.15, io.MouseWheel), 0.2, 20.0);
  const scene::Scene s = build(cam);
  scene::View view = scene::fit_view(s, size.x, size.y);
  view.zoom_at({0.5 * size.x, 0.5 * size.y}, state.zoom);
  draw_scene(*ImGui::GetWindowDrawList(), s, view, origin);
}

}  // namespace squama::gui
