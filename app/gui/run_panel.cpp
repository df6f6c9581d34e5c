#include "app/gui/run_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/gui/view_panel.h"
#include "engine/scene/run_scenes.h"

namespace squama::gui {

void open_run(RunMonitor& m, const std::string& dir) {
  m.dir_input = dir;
  m.folder = std::make_unique<RunFolder>(dir);
  m.folder->refresh();
  m.reloads = 0;
  m.curves_canvas = {};
  m.history_canvas = {};
}

void poll_run(RunMonitor& m, double now, double period) {
  if (!m.folder || now - m.last_poll < period) return;
  m.last_poll = now;
  if (m.folder->refresh()) ++m.reloads;
}

namespace {

void json_section(const char* name, const RunText& j) {
  if (j.text.empty()) return;
  if (ImGui::CollapsingHeader(name)) ImGui::TextUnformatted(j.text.c_str());
}

template <class Build>
void chart_tab(const char* name, const RunCsv& csv, CanvasState& canvas, Build build) {
  if (!ImGui::BeginTabItem(name)) return;
  if (csv.table)
    view_panel(name, canvas, [&] { return build(*csv.table); });
  else
    ImGui::TextDisabled("%s is not there (yet)", csv.file.path().filename().c_str());
  ImGui::EndTabItem();
}

}  // namespace

void run_panel(RunMonitor& m) {
  ImGui::SetNextItemWidth(-120);
  const bool enter =
      ImGui::InputText("##rundir", &m.dir_input, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Open run") || enter) open_run(m, m.dir_input);
  if (!m.folder) {
    ImGui::TextDisabled(
        "a run folder (curves.csv, design_history.csv, summary.json, eval.json, project.toml) "
        "or a batch folder (summary.md, curves.csv, significance.md)");
    return;
  }
  poll_run(m, ImGui::GetTime());
  RunFolder& f = *m.folder;
  std::string missing;
  for (const std::string& name : f.missing()) missing += (missing.empty() ? "" : ", ") + name;
  ImGui::TextDisabled("watching %s (%d reloads)%s%s", f.dir().c_str(), m.reloads,
                      missing.empty() ? "" : "; not there: ", missing.c_str());
  for (const std::string& p : f.problems())
    ImGui::TextColored({1.0f, 0.45f, 0.4f, 1}, "%s", p.c_str());
  json_section("summary.json", f.summary);
  json_section("eval.json", f.eval);
  json_section("summary.md (batch)", f.batch_summary);
  json_section("significance.md (batch)", f.significance);
  if (ImGui::BeginTabBar("run charts")) {
    chart_tab("curves", f.curves, m.curves_canvas,
              [](const CsvTable& t) { return scene::run_curves_scene(t); });
    chart_tab("design history", f.history, m.history_canvas,
              [](const CsvTable& t) { return scene::design_history_scene(t); });
    ImGui::EndTabBar();
  }
}

}  // namespace squama::gui
