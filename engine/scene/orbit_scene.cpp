#include "engine/scene/orbit_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/scene/palette.h"
#include "engine/util/angles.h"

namespace squama::scene {

namespace {

using P3 = std::array<double, 3>;

P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot3(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
P3 cross(const P3& a, const P3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
P3 unit(const P3& a) {
  const double n = std::sqrt(dot3(a, a));
  return n > 0 ? P3{a[0] / n, a[1] / n, a[2] / n} : a;
}

struct Facet {
  double depth;
  Triangle tri;
};

}  // namespace

Color shaded(Color base, double lambert) {
  const double k = 0.35 + 0.65 * std::clamp(lambert, 0.0, 1.0);
  auto ch = [&](std::uint8_t v) { return static_cast<std::uint8_t>(std::lround(std::min(255.0, v * k))); };
  return {ch(base.r), ch(base.g), ch(base.b), base.a};
}

Scene orbit_scene(const std::vector<MeshPart>& parts, const OrbitCamera& cam, const std::string& title,
                  const OrbitLimits& limits) {
  const double inf = std::numeric_limits<double>::infinity();
  P3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (const MeshPart& m : parts)
    for (const P3& v : m.vertices)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
  Scene s;
  s.title = title;
  if (!(hi[0] >= lo[0])) return s;
  const P3 centre{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  const double radius = std::max(0.5 * std::sqrt(dot3(sub(hi, lo), sub(hi, lo))), 1e-9);
  const double d = cam.distance * radius;
  const P3 eye{centre[0] + d * std::cos(cam.pitch) * std::cos(cam.yaw),
               centre[1] + d * std::cos(cam.pitch) * std::sin(cam.yaw), centre[2] + d * std::sin(cam.pitch)};
  const P3 fwd = unit(sub(centre, eye));
  const P3 right = unit(cross(fwd, {0, 0, 1}));
  const P3 up = cross(right, fwd);
  const P3 light = unit({-0.4 * right[0] + 0.6 * up[0] - fwd[0], -0.4 * right[1] + 0.6 * up[1] - fwd[1],
                         -0.4 * right[2] + 0.6 * up[2] - fwd[2]});
  const double focal = 1.0 / std::tan(0.5 * cam.fov_deg * kPi / 180.0);
  const double near = 1e-3 * radius;
  std::vector<Facet> facets;
  for (const MeshPart& m : parts) {
    for (const auto& t : m.triangles) {
      const P3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
      const P3 n = cross(sub(b, a), sub(c, a));
      if (dot3(n, sub(eye, a)) <= 0) continue;  // back face
      Vec2 q[3];
      double depth = 0.0;
      bool behind = false;
      const P3* corners[3] = {&a, &b, &c};
      for (int k = 0; k < 3; ++k) {
        const P3 rel = sub(*corners[k], eye);
        const double z = dot3(rel, fwd);
        behind = behind || z < near;
        q[k] = {focal * dot3(rel, right) / z, focal * dot3(rel, up) / z};
        depth += z;
      }
      if (behind) continue;
      const double area = 0.5 * std::abs(cross(q[1] - q[0], q[2] - q[0]));
      if (area < limits.min_area) continue;
      facets.push_back({depth, {q[0], q[1], q[2], shaded(m.color, dot3(unit(n), light))}});
    }
  }
  if (facets.size() > limits.max_facets) {
    std::nth_element(facets.begin(), facets.begin() + static_cast<long>(limits.max_facets), facets.end(),
                     [](const Facet& x, const Facet& y) { return x.depth < y.depth; });
    facets.resize(limits.max_facets);
  }
  std::sort(facets.begin(), facets.end(), [](const Facet& x, const Facet& y) { return x.depth > y.depth; });
  s.triangles.reserve(facets.size());
  for (const Facet& f : facets) s.triangles.push_back(f.tri);
  s.extent = padded(bounds_of(s), 0.06);
  if (s.extent.empty()) s.extent = {{-1, -1}, {1, 1}};
  if (!title.empty())
    s.labels.push_back({{s.extent.min.x, s.extent.max.y}, title, palette::ink, Align::left, 14.0f});
  return s;
}

}  // namespace squama::scene
