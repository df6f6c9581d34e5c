#include "engine/scene/scene.h"

#include <algorithm>

#include "engine/scene/palette.h"

namespace squama::scene {

Extent bounds_of(const Scene& s) {
  // Start from the first point seen, not from the origin.
  bool first = true;
  Extent e;
  auto add = [&](Vec2 p) {
    if (first) {
      e.min = e.max = p;
      first = false;
    }
    e.min = {std::min(e.min.x, p.x), std::min(e.min.y, p.y)};
    e.max = {std::max(e.max.x, p.x), std::max(e.max.y, p.y)};
  };
  for (const auto& l : s.polylines)
    for (Vec2 p : l.points) add(p);
  for (const auto& t : s.triangles)
    for (Vec2 p : {t.a, t.b, t.c}) add(p);
  for (const auto& b : s.boxes)
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        add(b.center + rotate(Vec2{sx * b.half_extent.x, sy * b.half_extent.y}, b.theta));
  for (const auto& c : s.circles) {
    add(c.center - Vec2{c.radius, c.radius});
    add(c.center + Vec2{c.radius, c.radius});
  }
  for (const auto& a : s.arrows) {
    add(a.from);
    add(a.to);
  }
  for (const auto& l : s.labels) add(l.at);
  return e;
}

void append(Scene& dst, const Scene& src, Vec2 offset) {
  for (auto l : src.polylines) {
    for (Vec2& p : l.points) p = p + offset;
    dst.polylines.push_back(std::move(l));
  }
  for (auto t : src.triangles) {
    t.a = t.a + offset;
    t.b = t.b + offset;
    t.c = t.c + offset;
    dst.triangles.push_back(t);
  }
  for (auto b : src.boxes) {
    b.center = b.center + offset;
    dst.boxes.push_back(b);
  }
  for (auto c : src.circles) {
    c.center = c.center + offset;
    dst.circles.push_back(c);
  }
  for (auto a : src.arrows) {
    a.from = a.from + offset;
    a.to = a.to + offset;
    dst.arrows.push_back(a);
  }
  for (auto l : src.labels) {
    l.at = l.at + offset;
    dst.labels.push_back(std::move(l));
  }
  Extent moved{src.extent.min + offset, src.extent.max + offset};
  if (dst.extent.empty()) {
    dst.extent = moved;
  } else if (!src.extent.empty()) {
    dst.extent.min = {std::min(dst.extent.min.x, moved.min.x), std::min(dst.extent.min.y, moved.min.y)};
    dst.extent.max = {std::max(dst.extent.max.x, moved.max.x), std::max(dst.extent.max.y, moved.max.y)};
  }
}

Extent padded(const Extent& e, double fraction) {
  Vec2 pad{fraction * (e.max.x - e.min.x), fraction * (e.max.y - e.min.y)};
  return {e.min - pad, e.max + pad};
}

namespace palette {

Color series(int i) {
  static constexpr Color colors[] = {{31, 119, 180, 255}, {214, 39, 40, 255},  {44, 160, 44, 255},
                                     {148, 103, 189, 255}, {255, 127, 14, 255}, {23, 190, 207, 255},
                                     {140, 86, 75, 255},  {227, 119, 194, 255}, {127, 127, 127, 255},
                                     {188, 189, 34, 255}};
  return colors[static_cast<size_t>(i) % (sizeof(colors) / sizeof(colors[0]))];
}

}  // namespace palette

}  // namespace squama::scene
