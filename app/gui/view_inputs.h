// What a rendered view needs, loaded from the files a user names: the
// project (or a run directory holding project.toml and trajectory.csv), an
// optional design file, trajectory and CSV; and the scene of each view.
#pragma once

#include <optional>
#include <string>

#include "engine/io/csv_table.h"
#include "engine/io/trajectory.h"
#include "engine/model/project.h"
#include "engine/scale/scale_library.h"
#include "engine/scene/scene.h"

namespace squama::gui {

struct ViewRequest {
  std::string source;  // project file or run directory
  std::string view;    // friction | topology | simulation | curves
  std::string design_file;
  std::string trajectory_file;
  std::string csv_file;
  std::string link;
  std::string scales_dir;
  std::optional<double> time;
};

struct ViewInputs {
  ViewRequest request;
  ScaleLibrary scales;
  Project project;
  std::optional<Trajectory> trajectory;
  std::optional<CsvTable> csv;
};

// Reads and validates everything the view needs; UserError (file:line) otherwise.
ViewInputs load_view_inputs(const ViewRequest& request);

// The robot at time t of the trajectory (its first link's path drawn), or
// at rest when there is no trajectory.
scene::Scene simulation_scene(const ViewInputs& in, double t);

// The scene of request.view.
scene::Scene view_scene(const ViewInputs& in);

}  // namespace squama::gui
