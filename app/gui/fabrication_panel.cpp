#include "app/gui/fabrication_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <chrono>

#include <fmt/format.h>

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
  orbit_canvas("##orbit", f.orbit, [&](const scene::OrbitCamera& cam) { return scene::orbit_scene(f.parts, cam, f.source); });
}

}  // namespace squama::gui
