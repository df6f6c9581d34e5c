#include "app/gui/run_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "app/gui/view_panel.h"
#include "engine/scene/run_scenes.h"
#include "engine/util/user_error.h"

namespace squama::gui {

namespace {

void read_batch(RunMonitor& m) {
  m.batch.reset();
  m.batch_error.clear();
  if (!is_batch_folder(m.folder->dir())) return;
  try {
    m.batch = read_batch_status(m.folder->dir());
  } catch (const UserError& e) {
    m.batch_error = e.what();
  }
}

}  // namespace

void open_run(RunMonitor& m, const std::string& dir) {
  m.dir_input = dir;
  m.folder = std::make_unique<RunFolder>(dir);
  m.folder->refresh();
  m.reloads = 0;
  m.curves_canvas = {};
  m.history_canvas = {};
  m.parent_batch.clear();
  read_batch(m);
}

void open_batch_run(RunMonitor& m, size_t index) {
  if (!m.batch || index >= m.batch->runs.size()) return;
  const std::string batch = m.batch->dir, run = m.batch->runs[index].dir;
  open_run(m, run);
  m.parent_batch = batch;
}

void poll_run(RunMonitor& m, double now, double period, double batch_period) {
  if (!m.folder) return;
  if ((m.batch || !m.batch_error.empty()) && now - m.last_batch_poll >= batch_period) {
    m.last_batch_poll = now;
    read_batch(m);
  }
  if (now - m.last_poll < period) return;
  m.last_poll = now;
  if (m.folder->refresh()) ++m.reloads;
}

namespace {

const char* state_text(RunState s) {
  switch (s) {
    case RunState::finished:
      return "finished";
    case RunState::partial:
      return "started";  // a checkpoint: running now, or resumes
    case RunState::pending:
      return "not started";
  }
  return "";
}

// The batch's runs, one row each; returns the row whose "open" was pressed, or -1.
int batch_runs_table(const BatchStatus& b) {
  const int n = static_cast<int>(b.runs.size());
  const std::string head =
      fmt::format("runs: {} finished, {} started, {} not started (of {}){}###batch runs",
                  b.count(RunState::finished), b.count(RunState::partial),
                  b.count(RunState::pending), n, b.name.empty() ? "" : ", batch " + b.name);
  int open = -1;
  if (!ImGui::CollapsingHeader(head.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return open;
  const float rows = static_cast<float>(std::min(n, 10) + 1);
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("##batch runs", 7, flags,
                         {0, rows * ImGui::GetFrameHeightWithSpacing() + 4}))
    return open;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (const char* c : {"project", "method", "seed", "state", b.metric.c_str(), "wall min", ""})
    ImGui::TableSetupColumn(c);
  ImGui::TableHeadersRow();
  for (int i = 0; i < n; ++i) {
    const BatchRunStatus& r = b.runs[i];
    ImGui::PushID(i);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.project_name.c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.method.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%llu", static_cast<unsigned long long>(r.seed));
    ImGui::TableNextColumn();
    if (r.state == RunState::pending)
      ImGui::TextDisabled("%s", state_text(r.state));
    else
      ImGui::TextUnformatted(state_text(r.state));
    ImGui::TableNextColumn();
    if (std::isfinite(r.metric)) ImGui::Text("%.4g", r.metric);
    ImGui::TableNextColumn();
    if (r.wall_seconds > 0) ImGui::Text("%.1f", r.wall_seconds / 60.0);
    ImGui::TableNextColumn();
    if (r.state != RunState::pending && ImGui::SmallButton("open")) open = i;
    ImGui::PopID();
  }
  ImGui::EndTable();
  return open;
}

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
  if (!m.parent_batch.empty()) {
    const std::string parent = m.parent_batch;
    if (ImGui::SmallButton("back to the batch")) {
      open_run(m, parent);
      return;
    }
    ImGui::SameLine();
    ImGui::TextDisabled("a run of %s; `squama gui %s` opens it with its project and policy",
                        parent.c_str(), m.folder->dir().c_str());
  }
  if (m.batch) {
    const int open = batch_runs_table(*m.batch);
    if (open >= 0) {
      open_batch_run(m, static_cast<size_t>(open));
      return;
    }
  } else if (!m.batch_error.empty()) {
    ImGui::TextColored({1.0f, 0.45f, 0.4f, 1}, "%s", m.batch_error.c_str());
  }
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
