// The workbench's Fabrication tab: an orbit view (engine/scene/orbit_scene.h)
// of the printable parts, generated from the edited project on request or
// read from a `squama fabricate` output directory. Drag orbits, wheel zooms.
#pragma once

#include <string>
#include <vector>

#include "app/gui/orbit_canvas.h"
#include "engine/model/project.h"
#include "engine/scale/scale_library.h"
#include "engine/scene/orbit_scene.h"

namespace squama::gui {

struct FabricationPreview {
  std::string dir_input;
  std::vector<scene::MeshPart> parts;
  std::string source;  // what `parts` came from
  std::string status;  // last error or timing
  OrbitState orbit;
};

// Generates the assembly of `project` (squama_fabrication); errors go to status.
void preview_project(FabricationPreview& preview, const Project& project, const ScaleLibrary& scales);
// Reads a fabricate output directory; errors go to status.
void preview_directory(FabricationPreview& preview, const std::string& dir);

void fabrication_panel(FabricationPreview& preview, const Project& project, const ScaleLibrary& scales,
                       bool valid);

}  // namespace squama::gui
