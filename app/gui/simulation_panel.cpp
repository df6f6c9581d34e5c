#include "app/gui/simulation_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>

#include "app/gui/view_panel.h"
#include "engine/model/rest_pose.h"
#include "engine/scene/live_scene.h"
#include "engine/scene/robot3d_scene.h"
#include "engine/scene/robot_scene.h"
#include "engine/problem/navigation_problem.h"

namespace squama::gui {

void sync_live_simulation(LiveSimulation& sim, const Project& project, const ScaleLibrary& scales) {
  if (sim.built_from == project && sim.built_policy == sim.policy_file &&
      sim.built_seed == sim.seed && sim.built_episode == sim.episode &&
      (sim.run || !sim.build_error.empty()))
    return;
  const bool was_playing = sim.run && sim.run->playing();
  sim.run.reset();
  sim.model.reset();
  sim.built_from = project;
  sim.built_policy = sim.policy_file;
  sim.built_seed = sim.seed;
  sim.built_episode = sim.episode;
  sim.build_error.clear();
  try {
    ActionRule policy;
    if (!sim.policy_file.empty() && is_policy_task(project.task.type))
      policy = navigation_policy_rule(load_policy(sim.policy_file), project, sim.policy_file);
    sim.model = std::make_unique<SimModel>(project, scales);
    LiveRunOptions options;
    options.frame_dt = 1.0 / 60.0;
    options.speed = sim.speed;
    options.seed = static_cast<std::uint64_t>(sim.seed);
    options.episode = static_cast<std::uint64_t>(sim.episode);
    sim.run = std::make_unique<LiveRun>(*sim.model, options, policy);
    sim.run->set_playing(was_playing);
  } catch (const UserError& e) {
    sim.build_error = e.what();
    sim.run.reset();
    sim.model.reset();
  }
}

bool shows_3d(const LiveSimulation& sim, const Project& project) {
  return sim.view == 0 ? project.sim.mode == SimMode::contact : sim.view == 2;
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

void view_and_policy_controls(LiveSimulation& sim, const Project& project) {
  ImGui::TextUnformatted("view:");
  ImGui::SameLine();
  ImGui::RadioButton(project.sim.mode == SimMode::contact ? "auto (3D)" : "auto (top)", &sim.view, 0);
  ImGui::SameLine();
  ImGui::RadioButton("top", &sim.view, 1);
  ImGui::SameLine();
  ImGui::RadioButton("3D", &sim.view, 2);
  if (!is_policy_task(project.task.type)) return;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-160);
  ImGui::InputTextWithHint("##policy", "policy.json (squama train --out DIR)", &sim.policy_input);
  ImGui::SameLine();
  if (ImGui::Button("Load policy")) sim.policy_file = sim.policy_input;
  ImGui::SameLine();
  if (ImGui::Button("None")) sim.policy_file.clear(), sim.policy_input.clear();
  // The start of episode K of `squama eval --seed S` (targets, the object).
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("seed##episode", &sim.seed);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("episode", &sim.episode);
  sim.seed = std::max(sim.seed, 0);
  sim.episode = std::max(sim.episode, 0);
}

}  // namespace

void simulation_panel(LiveSimulation& sim, const Project& project, const ScaleLibrary& scales, bool valid) {
  view_and_policy_controls(sim, project);
  if (valid) sync_live_simulation(sim, project, scales);
  const bool in_3d = shows_3d(sim, project);
  if (!valid || !sim.run) {
    if (valid)
      ImGui::TextWrapped("cannot simulate: %s", sim.build_error.c_str());
    else
      ImGui::TextDisabled("rest pose (fix the project to simulate it)");
    scene::RobotOverlay overlay;
    overlay.title = project.name + " at rest";
    if (in_3d) {
      orbit_canvas("##simulation3d", sim.orbit, [&](const scene::OrbitCamera& cam) {
        return scene::robot3d_scene(project, scene::upright_bodies(project, rest_poses(project)), overlay, cam);
      });
    } else {
      view_panel("##simulation", sim.canvas,
                 [&] { return scene::scene_from_poses(project, rest_poses(project), overlay); });
    }
    return;
  }
  sim.run->set_frame_dt(ImGui::GetIO().DeltaTime);
  sim.run->tick();
  transport_controls(sim);
  ImGui::TextDisabled("grey: COM path, red: friction per contact point, green: %s (%s)",
                      project.task.type == TaskType::delivery ? "zone, brown: object path" : "target",
                      sim.run->controller());
  if (in_3d) {
    ImGui::TextDisabled("drag: orbit, wheel: zoom");
    orbit_canvas("##simulation3d", sim.orbit,
                 [&](const scene::OrbitCamera& cam) { return scene::live_run_scene3d(*sim.run, cam); });
  } else {
    view_panel("##simulation", sim.canvas, [&] { return scene::live_run_scene(*sim.run); });
  }
}

}  // namespace squama::gui
