#include "app/gui/orientation_dial.h"

#include <imgui.h>

#include <cmath>

#include "engine/util/angles.h"

namespace squama::gui {

bool orientation_dial(const char* id, double* radians, float radius) {
  ImVec2 corner = ImGui::GetCursorScreenPos();
  ImVec2 centre{corner.x + radius, corner.y + radius};
  ImGui::InvisibleButton(id, {2 * radius, 2 * radius});
  bool changed = false;
  if (ImGui::IsItemActive()) {
    ImVec2 m = ImGui::GetIO().MousePos;
    float dx = m.x - centre.x, dy = centre.y - m.y;  // screen y points down
    if (dx * dx + dy * dy > 4.0f) {
      double deg = std::round(rad_to_deg(wrap_two_pi(std::atan2(dy, dx))) * 10.0) / 10.0;
      double snapped = wrap_two_pi(deg_to_rad(deg));
      if (snapped != *radians) {
        *radians = snapped;
        changed = true;
      }
    }
  }
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
  dl.AddCircleFilled(centre, radius, hot ? IM_COL32(80, 80, 95, 255) : IM_COL32(60, 60, 72, 255));
  dl.AddCircle(centre, radius, IM_COL32(160, 160, 170, 255));
  dl.AddLine({centre.x, centre.y}, {centre.x + radius, centre.y}, IM_COL32(120, 120, 130, 255));
  float a = static_cast<float>(*radians);
  dl.AddLine(centre, {centre.x + 0.9f * radius * std::cos(a), centre.y - 0.9f * radius * std::sin(a)},
             IM_COL32(250, 240, 90, 255), 2.0f);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%.1f deg (drag to turn)", rad_to_deg(*radians));
  return changed;
}

}  // namespace squama::gui
