#include "app/gui/simulation_panel.h"

#include <imgui.h>

#include <cstdio>

#include "app/gui/view_panel.h"
#include "engine/model/rest_pose.h"
#include "engine/scene/live_scene.h"
#include "engine/scene/robot_scene.h"

namespace squama::gui {

void sync_live_simulation(LiveSimulation& sim, const Project& project, const ScaleLibrary& scales) {
  if (sim.model && sim.built_from == project) return;
  const bool was_playing = sim.run && sim.run->playing();
  sim.run.reset();
  sim.model.reset();
  sim.built_from = project;
  sim.build_error.clear();
  try {
    sim.model = std::make_unique<SimModel>(project, scales);
    sim.run = std::make_unique<LiveRun>(*sim.model, LiveRunOptions{1.0 / 60.0, sim.speed, 4000});
    sim.run->set_playing(was_playing);
  } catch (const UserError& e) {
    sim.build_error = e.what();
    sim.model.reset();
  }
}

namespace {

void transport_controls(LiveSimulation& sim) {
  LiveRun& run = *sim.run;
  if (ImGui::Button(run.playing() ? "Pause" : "Play")) run.set_playing(!run.playing());
  ImGui::SameLine();
  if (ImGui::Button("Step")) {
    run.set_playing(false);
    run.step_frame();
  }
  ImGui::SameLine();
  if (ImGui::Button("Reset")) run.reset();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140);
  if (ImGui::SliderFloat("speed", &sim.speed, 0.05f, 10.0f, "%.2fx", ImGuiSliderFlags_Logarithmic))
    run.set_speed(sim.speed);
  int frame = static_cast<int>(run.cursor());
  const int last = static_cast<int>(run.frame_count()) - 1;
  ImGui::SetNextItemWidth(-1);
  char label[64];
  std::snprintf(label, sizeof label, "t = %.2f s of %.2f s", run.current().t, run.sim_time());
  if (ImGui::SliderInt("##scrub", &frame, 0, last, label)) {
    run.set_playing(false);
    run.scrub(static_cast<size_t>(frame));
  }
  if (!run.error().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1.0f, 0.45f, 0.4f, 1});
    ImGui::TextWrapped("simulation stopped: %s", run.error().c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace

void simulation_panel(LiveSimulation& sim, const Project& project, const ScaleLibrary& scales, bool valid) {
  if (valid) sync_live_simulation(sim, project, scales);
  if (!valid || !sim.run) {
    if (valid)
      ImGui::TextWrapped("cannot simulate: %s", sim.build_error.c_str());
    else
      ImGui::TextDisabled("rest pose (fix the project to simulate it)");
    view_panel("##simulation", sim.canvas, [&] {
      scene::RobotOverlay overlay;
      overlay.title = project.name + " at rest";
      return scene::scene_from_poses(project, rest_poses(project), overlay);
    });
    return;
  }
  sim.run->set_frame_dt(ImGui::GetIO().DeltaTime);
  sim.run->tick();
  transport_controls(sim);
  ImGui::TextDisabled("grey: COM path, red: friction per contact point (%s)",
                      project.task.type == TaskType::open_loop ? "open-loop gait" : "no gait: rest angles held");
  view_panel("##simulation", sim.canvas, [&] { return scene::live_run_scene(*sim.run); });
}

}  // namespace squama::gui
