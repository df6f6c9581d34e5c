// OSMesa, loaded at run time, and the handful of OpenGL 1.x calls that draw
// ImGui's triangles through it.
//
// Why not link libOSMesa: it exports the same gl* symbols as libGL, and one
// executable serves both the GLFW window (libGL/GLX) and offscreen rendering,
// so linked gl* calls would reach only one of them. Loading OSMesa with
// RTLD_LOCAL and calling through its own entry points keeps the two apart;
// the window uses ImGui's opengl2 backend over libGL as usual.
#pragma once

#include <imgui.h>

#include <memory>

#include "app/gui/image.h"

namespace squama::gui {

class OsmesaContext {
 public:
  // Creates a width x height RGBA context. Throws UserError when libOSMesa
  // cannot be loaded or the context cannot be created.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Uploads ImGui's font atlas (RGBA) and sets its texture id.
  void upload_fonts(ImFontAtlas& atlas);
  // Clears to `clear` and rasterises the draw data; returns the frame with
  // rows top to bottom and alpha forced to 255.
  Image render(const ImDrawData& data, ImVec4 clear);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace squama::gui
