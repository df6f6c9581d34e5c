// A picture as data (STYLE.md 2): flat 2D primitives in world coordinates
// (metres for robots; chart units for charts, +y up) that the app draws with
// one code path, windowed or offscreen. Line widths and text sizes are in
// pixels so they stay readable at any zoom.
//
// Draw order is fixed by kind: polylines, triangles, boxes, circles, arrows,
// labels (each kind in insertion order), so traces and grids sit under
// bodies and text is always on top.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/util/vec2.h"

namespace squama::scene {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Color&) const = default;
};

// An oriented rectangle (a link seen from above).
struct Box {
  Vec2 center;
  double theta = 0.0;  // rad, rotation of the box's +x axis
  Vec2 half_extent;    // half length (x) and half width (y)
  Color fill;
  Color outline;
  float outline_px = 1.5f;
};

struct Polyline {
  std::vector<Vec2> points;
  Color color;
  float width_px = 1.5f;
  bool closed = false;
  Color fill{0, 0, 0, 0};  // alpha > 0: filled (the polygon must be convex)
};

// A flat-filled triangle without outline or anti-aliasing: the facets of a
// projected 3D mesh (orbit_scene.h), which painter's order already sorts.
struct Triangle {
  Vec2 a, b, c;
  Color fill;
};

struct Arrow {
  Vec2 from;
  Vec2 to;
  Color color;
  float width_px = 2.0f;
  float head_px = 9.0f;
};

struct Circle {
  Vec2 center;
  double radius = 0.0;  // world units
  Color fill{0, 0, 0, 0};
  Color outline;
  float outline_px = 1.5f;
};

enum class Align { left, center, right };

struct Label {
  Vec2 at;  // anchor point; the text's vertical centre sits here
  std::string text;
  Color color;
  Align align = Align::left;
  float size_px = 13.0f;
};

// The world rectangle a view should show.
struct Extent {
  Vec2 min;
  Vec2 max;
  bool empty() const { return !(max.x > min.x) || !(max.y > min.y); }
};

struct Scene {
  std::string title;
  Color background{250, 250, 247, 255};
  Extent extent;
  std::vector<Polyline> polylines;
  std::vector<Triangle> triangles;
  std::vector<Box> boxes;
  std::vector<Circle> circles;
  std::vector<Arrow> arrows;
  std::vector<Label> labels;
};

// The bounding rectangle of every primitive (labels by their anchor only).
Extent bounds_of(const Scene& s);
// Appends `src` to `dst`, shifted by `offset`; extents are merged.
void append(Scene& dst, const Scene& src, Vec2 offset);
// Grows the extent by `fraction` of its size on every side.
Extent padded(const Extent& e, double fraction);

}  // namespace squama::scene
