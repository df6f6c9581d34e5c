// The GLFW window that hosts the workbench (ImGui's GLFW + OpenGL2 backends
// over libGL).
#pragma once

#include <string>

#include "app/gui/workbench.h"

namespace squama::gui {

struct WindowOptions {
  int width = 1500;
  int height = 900;
  int max_frames = 0;      // > 0: close after that many frames (smoke tests)
  std::string screenshot;  // non-empty: save the last frame as PNG
};

// Runs until the window closes. UserError when no display or GL is available.
void run_gui_window(Workbench& wb, const WindowOptions& options);

}  // namespace squama::gui
