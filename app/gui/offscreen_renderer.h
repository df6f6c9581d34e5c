// Renders scenes to images without a display: an ImGui context of its own
// draws the scene with draw_scene (the GUI's code path) and OSMesa
// rasterises it. Create one per image size and reuse it for sequences.
#pragma once

#include <functional>
#include <memory>

#include "app/gui/image.h"
#include "engine/scene/scene.h"
#include "engine/scene/view.h"

namespace squama::gui {

class OffscreenRenderer {
 public:
  // Throws UserError when OSMesa is unavailable or the size is out of 16..8192.
  OffscreenRenderer(int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int width() const;
  int height() const;
  // The scene through fit_view(scene, width, height), as tests expect.
  Image render(const scene::Scene& scene);
  Image render(const scene::Scene& scene, const scene::View& view);
  // Any ImGui frame (e.g. the workbench), drawn by `draw` between NewFrame and Render.
  Image render_ui(const std::function<void()>& draw);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace squama::gui
