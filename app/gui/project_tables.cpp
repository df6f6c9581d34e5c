// The link and joint tables of the project editor.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cfloat>
#include <string>

#include "app/gui/orientation_dial.h"
#include "app/gui/workbench.h"
#include "engine/edit/project_edit.h"
#include "engine/util/angles.h"

namespace squama::gui {

namespace {

constexpr ImGuiTableFlags kTableFlags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg |
                                        ImGuiTableFlags_ScrollX | ImGuiTableFlags_SizingFixedFit;

// Tables scroll sideways; their height fits their rows (plus header and scrollbar).
ImVec2 table_size(size_t rows) {
  return {0, (static_cast<float>(rows) + 1.0f) * ImGui::GetFrameHeightWithSpacing() +
                 ImGui::GetStyle().ScrollbarSize + 4.0f};
}

void positive(const char* id, double* v, const char* format = "%.4g") {
  ImGui::SetNextItemWidth(70);
  double value = *v;
  if (ImGui::InputDouble(id, &value, 0, 0, format) && value > 0) *v = value;
}

void number(const char* id, double* v, float width = 60) {
  ImGui::SetNextItemWidth(width);
  ImGui::InputDouble(id, v, 0, 0, "%.4g");
}

// Edits an angle stored in radians, shown in degrees.
void degrees(const char* id, double* rad, float width = 60) {
  double deg = rad_to_deg(*rad);
  ImGui::SetNextItemWidth(width);
  if (ImGui::InputDouble(id, &deg, 0, 0, "%.1f")) *rad = deg_to_rad(deg);
}

void vec2(const char* id, Vec2* v) {
  double xy[2] = {v->x, v->y};
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputScalarN(id, ImGuiDataType_Double, xy, 2, nullptr, nullptr, "%.4g")) *v = {xy[0], xy[1]};
}

bool link_combo(const char* id, const Project& p, int* link) {
  ImGui::SetNextItemWidth(90);
  const char* preview = *link >= 0 && *link < static_cast<int>(p.links.size()) ? p.links[*link].name.c_str() : "?";
  bool changed = false;
  if (ImGui::BeginCombo(id, preview)) {
    for (int i = 0; i < static_cast<int>(p.links.size()); ++i)
      if (ImGui::Selectable(p.links[i].name.c_str(), i == *link)) *link = i, changed = true;
    ImGui::EndCombo();
  }
  return changed;
}

}  // namespace

void link_table(Workbench& wb) {
  Project& p = wb.project;
  int remove = -1;
  if (ImGui::BeginTable("links", 10, kTableFlags, table_size(p.links.size()))) {
    for (const char* h : {"name", "length m", "width m", "height m", "mass kg", "scale",
                          "orientation", "frozen", "standalone", ""})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (int i = 0; i < static_cast<int>(p.links.size()); ++i) {
      Link& l = p.links[i];
      ImGui::PushID(i);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      std::string name = l.name;
      ImGui::SetNextItemWidth(90);
      if (ImGui::InputText("##name", &name)) edit::rename_link(p, i, name);
      ImGui::TableNextColumn();
      positive("##length", &l.length);
      ImGui::TableNextColumn();
      positive("##width", &l.width);
      ImGui::TableNextColumn();
      positive("##height", &l.height);
      ImGui::TableNextColumn();
      positive("##mass", &l.mass);
      ImGui::TableNextColumn();
      ImGui::SetNextItemWidth(110);
      if (ImGui::BeginCombo("##scale", l.scale.c_str())) {
        for (const std::string& id : wb.scales.ids())
          if (ImGui::Selectable(id.c_str(), id == l.scale)) edit::set_scale(p, i, id, wb.scales);
        ImGui::EndCombo();
      }
      ImGui::TableNextColumn();
      p.design.orientation.resize(p.links.size(), 0.0);
      p.design.frozen.resize(p.links.size(), false);
      double d = p.design.orientation[i];
      if (orientation_dial("##dial", &d, 11.0f)) edit::set_orientation(p, i, d);
      ImGui::SameLine();
      degrees("##orientation", &d, 55);
      if (d != p.design.orientation[i]) edit::set_orientation(p, i, d);
      ImGui::TableNextColumn();
      bool frozen = p.design.frozen[i];
      if (ImGui::Checkbox("##frozen", &frozen)) p.design.frozen[i] = frozen;
      ImGui::TableNextColumn();
      ImGui::Checkbox("##standalone", &l.standalone);
      ImGui::TableNextColumn();
      if (ImGui::SmallButton("remove")) remove = i;
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  if (remove >= 0) edit::remove_link(p, remove);
  const std::string scale = p.links.empty() ? wb.scales.ids().front() : p.links.back().scale;
  if (ImGui::Button("add link")) edit::add_link(p, scale);
  ImGui::SameLine();
  if (!p.links.empty() && ImGui::Button("add link at the tail (with a joint)"))
    edit::add_link(p, scale, static_cast<int>(p.links.size()) - 1);
}

void joint_table(Workbench& wb) {
  Project& p = wb.project;
  int remove = -1;
  if (ImGui::BeginTable("joints", 14, kTableFlags, table_size(p.joints.size()))) {
    for (const char* h : {"name", "parent", "child", "parent anchor m", "child anchor m", "rest deg",
                          "limits deg", "servo id", "kp", "ki", "kd", "torque N m", "speed deg/s", ""})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (int i = 0; i < static_cast<int>(p.joints.size()); ++i) {
      Joint& j = p.joints[i];
      ImGui::PushID(i);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::SetNextItemWidth(80);
      ImGui::InputText("##name", &j.name);
      ImGui::TableNextColumn();
      link_combo("##parent", p, &j.parent);
      ImGui::TableNextColumn();
      link_combo("##child", p, &j.child);
      ImGui::TableNextColumn();
      vec2("##pa", &j.parent_anchor);
      ImGui::TableNextColumn();
      vec2("##ca", &j.child_anchor);
      ImGui::TableNextColumn();
      degrees("##rest", &j.rest_angle);
      ImGui::TableNextColumn();
      degrees("##lower", &j.lower, 50);
      ImGui::SameLine();
      degrees("##upper", &j.upper, 50);
      ImGui::TableNextColumn();
      ImGui::SetNextItemWidth(50);
      ImGui::InputInt("##servo", &j.servo_id, 0);
      ImGui::TableNextColumn();
      number("##kp", &j.kp);
      ImGui::TableNextColumn();
      number("##ki", &j.ki);
      ImGui::TableNextColumn();
      number("##kd", &j.kd);
      ImGui::TableNextColumn();
      positive("##torque", &j.torque_limit);
      ImGui::TableNextColumn();
      degrees("##speed", &j.max_speed);
      ImGui::TableNextColumn();
      if (ImGui::SmallButton("remove")) remove = i;
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  if (remove >= 0) edit::remove_joint(p, remove);
  if (p.links.size() >= 2 && ImGui::Button("add joint"))
    edit::add_joint(p, 0, static_cast<int>(p.links.size()) - 1);
}

}  // namespace squama::gui
