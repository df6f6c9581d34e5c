#include "engine/scene/view.h"

#include <algorithm>
#include <cmath>

namespace squama::scene {

void View::zoom_at(Vec2 pixel, double factor) {
  Vec2 w = to_world(pixel);
  scale *= factor;
  offset = {pixel.x - scale * w.x, pixel.y + scale * w.y};
}

View fit_view(const Extent& extent, double width, double height, double margin_px) {
  Extent e = extent;
  double ex = e.max.x - e.min.x, ey = e.max.y - e.min.y;
  if (!(ex > 0)) ex = std::max(std::abs(ey), 1.0);
  if (!(ey > 0)) ey = ex;
  Vec2 centre{0.5 * (e.min.x + e.max.x), 0.5 * (e.min.y + e.max.y)};
  double usable_w = std::max(width - 2 * margin_px, 1.0);
  double usable_h = std::max(height - 2 * margin_px, 1.0);
  View v;
  v.width = width;
  v.height = height;
  v.scale = std::min(usable_w / ex, usable_h / ey);
  v.offset = {0.5 * width - v.scale * centre.x, 0.5 * height + v.scale * centre.y};
  return v;
}

View fit_view(const Scene& scene, double width, double height, double margin_px) {
  return fit_view(scene.extent.empty() ? bounds_of(scene) : scene.extent, width, height, margin_px);
}

}  // namespace squama::scene
