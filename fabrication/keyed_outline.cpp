#include "fabrication/keyed_outline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/util/check.h"

namespace squama::fab {

std::vector<Vec2> keyed_outline(double length, double width, double chamfer) {
  SQUAMA_ASSERT(chamfer > 0 && chamfer < std::min(length, width / 2), "chamfer must fit the outline");
  const double hx = length / 2, hy = width / 2;
  return {{-hx, -hy}, {hx - chamfer, -hy}, {hx, -hy + chamfer},
          {hx, hy - chamfer}, {hx - chamfer, hy}, {-hx, hy}};
}

double offset_chamfer(double plug_chamfer, double clearance) {
  // The chamfer line x + y = hx + hy - a moves out by c * sqrt(2) in x + y,
  // the sides by c each: a' = a + 2c - sqrt(2) c.
  return plug_chamfer + (2.0 - std::sqrt(2.0)) * clearance;
}

std::vector<Vec2> placed_outline(const std::vector<Vec2>& outline, Vec2 centre, double angle) {
  std::vector<Vec2> out;
  out.reserve(outline.size());
  for (const Vec2& p : outline) out.push_back(centre + rotate(p, angle));
  return out;
}

bool inside_convex(const std::vector<Vec2>& polygon, Vec2 p, double tol) {
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon[i], e = polygon[(i + 1) % n] - a;
    if (cross(e, p - a) < -tol * norm(e)) return false;  // right of an edge: outside
  }
  return true;
}

double distance_to_convex(const std::vector<Vec2>& polygon, Vec2 p) {
  if (inside_convex(polygon, p, 0.0)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon[i], e = polygon[(i + 1) % n] - a;
    const double t = std::clamp(dot(p - a, e) / dot(e, e), 0.0, 1.0);
    d = std::min(d, norm(p - (a + t * e)));
  }
  return d;
}

bool contains_point(const std::vector<Vec2>& points, Vec2 p) {
  for (Vec2 q : points)
    if (norm(q - p) < 1e-9) return true;
  return false;
}

}  // namespace squama::fab
