#include "app/gui/workbench.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>

#include "app/gui/view_panel.h"

#include "engine/edit/project_edit.h"
#include "engine/edit/project_validation.h"
#include "engine/io/data_dir.h"
#include "engine/parsing/project_reader.h"
#include "engine/parsing/project_writer.h"
#include "engine/scene/friction_chart.h"
#include "engine/scene/topology_scene.h"
#include "engine/util/user_error.h"

namespace squama::gui {

namespace {

void friction_panel(Workbench& wb) {
  const Project& p = wb.project;
  if (wb.friction_link >= static_cast<int>(p.links.size())) wb.friction_link = -1;
  const char* preview = wb.friction_link < 0 ? "every link" : p.links[wb.friction_link].name.c_str();
  ImGui::SetNextItemWidth(160);
  if (ImGui::BeginCombo("link", preview)) {
    if (ImGui::Selectable("every link", wb.friction_link < 0)) wb.friction_link = -1;
    for (int i = 0; i < static_cast<int>(p.links.size()); ++i)
      if (ImGui::Selectable(p.links[i].name.c_str(), i == wb.friction_link)) wb.friction_link = i;
    ImGui::EndCombo();
  }
  view_panel("##friction", wb.friction_canvas,
             [&] { return scene::friction_charts_scene(p, wb.scales, wb.friction_link); });
}

void validation_box(const Workbench& wb) {
  if (wb.error.empty()) {
    ImGui::TextColored({0.2f, 0.7f, 0.3f, 1}, "valid: squama check accepts this project");
  } else {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1.0f, 0.45f, 0.4f, 1});
    ImGui::TextWrapped("%s", wb.error.c_str());
    ImGui::PopStyleColor();
    ImGui::TextDisabled("(line numbers refer to the file Save writes)");
  }
}

void editor_pane(Workbench& wb) {
  if (ImGui::Button("Save")) save(wb);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-80);
  ImGui::InputText("##path", &wb.save_path);
  ImGui::SameLine();
  ImGui::TextUnformatted(dirty(wb) ? "modified" : "saved");
  if (!wb.status.empty()) ImGui::TextWrapped("%s", wb.status.c_str());
  ImGui::SetNextItemWidth(200);
  ImGui::InputText("project name", &wb.project.name);
  validation_box(wb);
  ImGui::Separator();
  ImGui::TextUnformatted("Links");
  link_table(wb);
  ImGui::Separator();
  ImGui::TextUnformatted("Joints");
  joint_table(wb);
  ImGui::Separator();
  if (ImGui::CollapsingHeader("Task", ImGuiTreeNodeFlags_DefaultOpen)) task_fields(wb);
  if (ImGui::CollapsingHeader("Simulation")) simulation_fields(wb);
}

}  // namespace

Workbench open_workbench(const std::string& project_file, const std::string& scales_dir,
                         const std::string& policy_file) {
  Workbench wb;
  wb.scales = ScaleLibrary::load(scales_dir_or_default(scales_dir));
  if (wb.scales.ids().empty()) throw UserError(wb.scales.dir().string() + ": the scale library is empty");
  if (project_file.empty()) {
    wb.project.name = "untitled";
    edit::add_link(wb.project, wb.scales.ids().front());
    wb.save_path = "untitled.toml";
  } else if (std::filesystem::is_directory(project_file)) {
    open_run(wb.run, project_file);
    wb.show_run_tab = true;
    const std::filesystem::path inner = wb.run.folder->project_file();
    if (wb.run.folder->has_project()) {
      wb.project = read_project(inner.string(), wb.scales);
      wb.save_path = inner.string();
    } else {  // a batch, or a run that has not written its project yet: never save into it
      wb.project.name = "untitled";
      edit::add_link(wb.project, wb.scales.ids().front());
      wb.save_path = "untitled.toml";
    }
    const std::filesystem::path policy = std::filesystem::path(project_file) / "policy.json";
    if (std::filesystem::exists(policy)) wb.simulation.policy_file = policy.string();
  } else {
    wb.project = read_project(project_file, wb.scales);
    wb.save_path = project_file;
  }
  if (!policy_file.empty()) {
    if (!std::filesystem::exists(policy_file)) throw UserError(policy_file + ": no such policy file");
    wb.simulation.policy_file = policy_file;
  }
  wb.simulation.policy_input = wb.simulation.policy_file;
  wb.saved = wb.project;
  revalidate(wb);
  return wb;
}

void revalidate(Workbench& wb) {
  if (wb.ever_validated && wb.validated == wb.project) return;
  wb.error = edit::validation_error(wb.project, wb.scales);
  wb.validated = wb.project;
  wb.ever_validated = true;
}

bool dirty(const Workbench& wb) { return !(wb.saved == wb.project); }

void save(Workbench& wb) {
  try {
    write_project(wb.project, wb.save_path);
    wb.saved = wb.project;
    wb.status = "wrote " + wb.save_path + (wb.error.empty() ? "" : " (it does not validate yet)");
  } catch (const UserError& e) {
    wb.status = std::string("save failed: ") + e.what();
  }
}

void draw_workbench(Workbench& wb) {
  revalidate(wb);
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->WorkPos);
  ImGui::SetNextWindowSize(vp->WorkSize);
  ImGui::Begin("squama", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  float left = 0.5f * ImGui::GetContentRegionAvail().x;
  ImGui::BeginChild("editor", {left, 0}, true, ImGuiWindowFlags_HorizontalScrollbar);
  editor_pane(wb);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("views", {0, 0}, true);
  if (ImGui::BeginTabBar("view tabs")) {
    if (ImGui::BeginTabItem("Simulation")) {
      simulation_panel(wb.simulation, wb.project, wb.scales, wb.error.empty());
      ImGui::EndTabItem();
    }
    const ImGuiTabItemFlags run_flags = wb.show_run_tab ? ImGuiTabItemFlags_SetSelected : 0;
    wb.show_run_tab = false;
    if (ImGui::BeginTabItem("Run", nullptr, run_flags)) {
      run_panel(wb.run);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Fabrication")) {
      fabrication_panel(wb.fabrication, wb.project, wb.scales, wb.error.empty());
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Friction")) {
      friction_panel(wb);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Topology")) {
      view_panel("##topology", wb.topology_canvas, [&] { return scene::topology_scene(wb.project); });
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("TOML")) {
      std::string text = project_to_toml(wb.project);
      ImGui::InputTextMultiline("##toml", &text, ImGui::GetContentRegionAvail(), ImGuiInputTextFlags_ReadOnly);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace squama::gui
