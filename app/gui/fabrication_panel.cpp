#include "app/gui/fabrication_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <chrono>

#include <fmt/format.h>

#include "app/gui/scene_draw.h"
#include "engine/scene/view.h"
#include "engine/util/user_error.h"
#include "fabrication/fabrication_preview.h"

namespace squama::gui {

void preview_project(FabricationPreview& f, const Project& project, const ScaleLibrary& scales) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    f.parts = fab::preview_parts(fab::generate_assembly(project, scales));
    f.source = project.name;
    f.status = fmt::format("generated {} parts in {:.2f} s", f.parts.size(),
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  } catch (const UserError& e) {
    f.status = std::string("cannot fabricate: ") + e.what();
  }
}

void preview_directory(FabricationPreview& f, const std::string& dir) {
  try {
    f.parts = fab::preview_parts(fab::read_fabrication_dir(dir));
    f.source = dir;
    f.status = fmt::format("read {} parts", f.parts.size());
  } catch (const UserError& e) {
    f.status = e.what();
  }
}

namespace {

void orbit_canvas(FabricationPreview& f) {
  ImVec2 size = ImGui::GetContentRegionAvail();
  size = {std::max(size.x, 50.0f), std::max(size.y, 50.0f)};
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##orbit", size);
  const ImGuiIO& io = ImGui::GetIO();
  scene::OrbitCamera& cam = f.camera;
  if (ImGui::IsItemActive()) {
    cam.yaw -= 0.01 * io.MouseDelta.x;
    cam.pitch = std::clamp(cam.pitch + 0.01 * io.MouseDelta.y, -1.5, 1.5);
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0)
    f.zoom = std::clamp(f.zoom * std::pow(1.15, io.MouseWheel), 0.2, 20.0);
  const scene::Scene s = scene::orbit_scene(f.parts, cam, f.source);
  scene::View view = scene::fit_view(s, size.x, size.y);
  view.zoom_at({0.5 * size.x, 0.5 * size.y}, f.zoom);
  draw_scene(*ImGui::GetWindowDrawList(), s, view, origin);
}

}  // namespace

void fabrication_panel(FabricationPreview& f, const Project& project, const ScaleLibrary& scales, bool valid) {
  ImGui::BeginDisabled(!valid);
  if (ImGui::Button("Generate from project")) preview_project(f, project, scales);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-110);
  ImGui::InputText("##fabdir", &f.dir_input);
  ImGui::SameLine();
  if (ImGui::Button("Open folder")) preview_directory(f, f.dir_input);
  if (!f.status.empty()) ImGui::TextWrapped("%s", f.status.c_str());
  if (f.parts.empty()) {
    ImGui::TextDisabled("generate the chassis and scales of this design, or open a `squama fabricate` folder");
    return;
  }
  ImGui::TextDisabled("drag: orbit, wheel: zoom");
  orbit_canvas(f);
}

}  // namespace squama::gui
