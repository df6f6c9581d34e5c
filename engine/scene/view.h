// The transform from scene (world) coordinates to pixels of a canvas:
// uniform scale, +y up in the world and down on screen. The GUI pans and
// zooms it; offscreen rendering and the tests use fit_view, so a test can
// find where a world point lands in a rendered image.
#pragma once

#include "engine/scene/scene.h"

namespace squama::scene {

struct View {
  double scale = 1.0;    // pixels per world unit
  Vec2 offset;           // pixel position of the world origin
  double width = 0.0;    // canvas size, pixels
  double height = 0.0;

  Vec2 to_pixel(Vec2 world) const { return {offset.x + scale * world.x, offset.y - scale * world.y}; }
  Vec2 to_world(Vec2 pixel) const {
    return {(pixel.x - offset.x) / scale, (offset.y - pixel.y) / scale};
  }
  // Zooms by `factor` keeping the world point under `pixel` fixed.
  void zoom_at(Vec2 pixel, double factor);
  void pan(Vec2 pixel_delta) { offset = offset + pixel_delta; }
};

inline constexpr double kViewMarginPx = 16.0;

// Shows `extent` centred in a width x height canvas with `margin_px` on each
// side (the scene's own extent, or its bounds when that is empty).
View fit_view(const Extent& extent, double width, double height, double margin_px = kViewMarginPx);
View fit_view(const Scene& scene, double width, double height, double margin_px = kViewMarginPx);

}  // namespace squama::scene
