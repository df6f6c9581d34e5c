// An orbit canvas: drag orbits the camera, the wheel zooms; the scene that
// `build(camera)` makes fills the remaining space. Shared by the
// Fabrication tab and the Simulation tab's 3D view.
#pragma once

#include <functional>

#include "engine/scene/orbit_scene.h"

namespace squama::gui {

struct OrbitState {
  scene::OrbitCamera camera;
  double zoom = 1.0;  // on top of fitting the scene to the canvas
};

void orbit_canvas(const char* id, OrbitState& state,
                  const std::function<scene::Scene(const scene::OrbitCamera&)>& build);

}  // namespace squama::gui
