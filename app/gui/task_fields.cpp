// The editor's task and simulation fields: what a project's [task] and
// [simulation] hold for the task it sets (the type itself is chosen in the
// file: switching it needs a gait or an object the editor does not make).
// Values go straight into the project; validation (engine/edit/
// project_validation.h) judges them, and the Save button writes them.
#include <imgui.h>

#include <string>
#include <vector>

#include "app/gui/workbench.h"
#include "engine/model/enum_names.h"
#include "engine/util/angles.h"

namespace squama::gui {

namespace {

constexpr float kField = 90.0f;

template <class E>
void choice(const char* label, const NameTable<E>& table, E* value) {
  ImGui::SetNextItemWidth(2 * kField);
  if (ImGui::BeginCombo(label, name_of(table, *value))) {
    for (const auto& [v, name] : table)
      if (ImGui::Selectable(name, v == *value)) *value = v;
    ImGui::EndCombo();
  }
}

void draw(const std::vector<EditorField>& fields) {
  for (const EditorField& f : fields) {
    ImGui::SetNextItemWidth(f.kind == EditorField::Kind::vec2 ? 2 * kField : kField);
    switch (f.kind) {
      case EditorField::Kind::number:
        ImGui::InputDouble(f.label, f.value, 0, 0, "%.4g");
        break;
      case EditorField::Kind::degrees: {
        double deg = rad_to_deg(*f.value);
        if (ImGui::InputDouble(f.label, &deg, 0, 0, "%.1f")) *f.value = deg_to_rad(deg);
        break;
      }
      case EditorField::Kind::vec2: {
        double xy[2] = {f.vec->x, f.vec->y};
        if (ImGui::InputScalarN(f.label, ImGuiDataType_Double, xy, 2, nullptr, nullptr, "%.4g"))
          *f.vec = {xy[0], xy[1]};
        break;
      }
    }
  }
}

}  // namespace

std::vector<EditorField> task_field_list(Project& p) {
  using K = EditorField::Kind;
  Task& t = p.task;
  std::vector<EditorField> f;
  auto add = [&f](const char* label, K kind, double* v) { f.push_back({label, kind, v, nullptr}); };
  switch (t.type) {
    case TaskType::open_loop:
      if (t.objective == Objective::displacement) add("direction deg", K::degrees, &t.direction);
      break;
    case TaskType::point_navigation:
      add("episode s", K::number, &t.episode_seconds);
      add("target distance m (0: one body length)", K::number, &t.target_distance);
      add("arrival radius m", K::number, &t.arrival_radius);
      add("arrival bonus (body lengths)", K::number, &t.arrival_bonus);
      if (t.targets == TargetPattern::line) add("line angle deg", K::degrees, &t.line_angle);
      break;
    case TaskType::delivery: {
      DeliverySettings& d = t.delivery;
      add("episode s", K::number, &t.episode_seconds);
      add("object distance min m", K::number, &d.object_distance_min);
      add("object distance max m", K::number, &d.object_distance_max);
      add("object angle +- deg", K::degrees, &d.object_angle);
      add("object spin +- deg", K::degrees, &d.object_spin);
      f.push_back({"zone m (head frame)", K::vec2, nullptr, &d.zone});
      add("zone radius m", K::number, &d.zone_radius);
      add("approach weight", K::number, &d.approach_weight);
      add("delivery weight", K::number, &d.delivery_weight);
      add("completion bonus", K::number, &d.completion_bonus);
      break;
    }
    case TaskType::ski: {
      SkiSettings& k = t.ski;
      add("episode s", K::number, &t.episode_seconds);
      f.push_back({"target m (head frame)", K::vec2, nullptr, &k.target});
      add("stop radius m", K::number, &k.stop_radius);
      add("stop speed m/s", K::number, &k.stop_speed);
      add("brake radius m", K::number, &k.brake_radius);
      add("progress weight", K::number, &k.progress_weight);
      add("speed weight", K::number, &k.speed_weight);
      add("overshoot weight", K::number, &k.overshoot_weight);
      add("stop bonus", K::number, &k.stop_bonus);
      add("fall penalty", K::number, &k.fall_penalty);
      add("fall tilt deg", K::degrees, &k.fall_tilt);
      break;
    }
    case TaskType::none:
      break;
  }
  return f;
}

std::vector<EditorField> simulation_field_list(Project& p) {
  using K = EditorField::Kind;
  SimulationSettings& s = p.sim;
  return {{"time step s", K::number, &s.time_step, nullptr},
          {"control rate Hz", K::number, &s.control_rate, nullptr},
          {"duration s", K::number, &s.duration, nullptr},
          {"gravity m/s^2", K::number, &s.gravity, nullptr}};
}

void task_fields(Workbench& wb) {
  Project& p = wb.project;
  Task& t = p.task;
  ImGui::PushID("task");
  ImGui::Text("type: %s", name_of(task_type_names(), t.type));
  if (t.type == TaskType::none) ImGui::TextDisabled("no task: set [task] type in the file");
  if (t.type == TaskType::open_loop) choice("objective", objective_names(), &t.objective);
  if (t.type == TaskType::point_navigation) choice("targets", target_pattern_names(), &t.targets);
  if (t.type == TaskType::delivery) {
    DeliverySettings& d = t.delivery;
    ImGui::SetNextItemWidth(2 * kField);
    const bool valid = d.object >= 0 && d.object < static_cast<int>(p.world.objects.size());
    if (ImGui::BeginCombo("object", valid ? p.world.objects[d.object].name.c_str() : "?")) {
      for (int k = 0; k < static_cast<int>(p.world.objects.size()); ++k)
        if (ImGui::Selectable(p.world.objects[k].name.c_str(), k == d.object)) d.object = k;
      ImGui::EndCombo();
    }
  }
  draw(task_field_list(p));
  ImGui::PopID();
}

void simulation_fields(Workbench& wb) {
  SimulationSettings& s = wb.project.sim;
  ImGui::PushID("simulation");
  ImGui::Text("mode: %s", name_of(sim_mode_names(), s.mode));
  choice("integrator", integrator_names(), &s.integrator);
  draw(simulation_field_list(wb.project));
  ImGui::PopID();
}

}  // namespace squama::gui
