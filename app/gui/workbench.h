// The GUI's state: the project being edited, its validation, the save
// target and the view panels. draw_workbench() lays out one frame; it works
// inside any ImGui frame (window or offscreen).
#pragma once

#include <string>
#include <vector>

#include "app/gui/fabrication_panel.h"
#include "app/gui/run_panel.h"
#include "app/gui/scene_canvas.h"
#include "app/gui/simulation_panel.h"
#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama::gui {

struct Workbench {
  ScaleLibrary scales;
  Project project;
  std::string save_path;   // where Save writes
  Project saved;           // content at the last load or save (dirty check)
  Project validated;       // content the current `error` belongs to
  bool ever_validated = false;
  std::string error;       // "" = valid (the message `squama check` would print)
  std::string status;      // result of the last save
  int friction_link = -1;  // -1 = every link
  CanvasState friction_canvas, topology_canvas;
  LiveSimulation simulation;
  RunMonitor run;
  bool show_run_tab = false;  // select the Run tab on the next frame (opened on a run folder)
  FabricationPreview fabrication;
};

// Loads `project_file` (a new one-link project when empty). A directory is a
// run or batch folder: the run monitor watches it, its project.toml, if any,
// is loaded (else a new project, saved as untitled.toml, never into the
// folder) and its policy.json drives the live simulation. `policy_file`
// (optional) names the policy instead. UserError for a bad file, as `squama
// check` reports it.
Workbench open_workbench(const std::string& project_file, const std::string& scales_dir,
                         const std::string& policy_file = "");

// Re-runs validation when the project changed since the last run.
void revalidate(Workbench& wb);
bool dirty(const Workbench& wb);
// Writes the project TOML to wb.save_path; the outcome goes to wb.status.
void save(Workbench& wb);

void draw_workbench(Workbench& wb);

// The editor tables (app/gui/project_tables.cpp) and the task and
// simulation fields (app/gui/task_fields.cpp).
void link_table(Workbench& wb);
void joint_table(Workbench& wb);
void task_fields(Workbench& wb);
void simulation_fields(Workbench& wb);

// The numeric fields those show for a project (choices are drawn apart):
// labels with the project member each edits, for the task's type.
struct EditorField {
  enum class Kind { number, degrees, vec2 };  // degrees: the member holds radians
  const char* label;
  Kind kind;
  double* value;  // number, degrees
  Vec2* vec;      // vec2
};
std::vector<EditorField> task_field_list(Project& project);
std::vector<EditorField> simulation_field_list(Project& project);

}  // namespace squama::gui
