#include "engine/scene/robot3d_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/model/rest_pose.h"
#include "engine/scene/palette.h"
#include "engine/util/angles.h"
#include "engine/util/check.h"

namespace squama::scene {

namespace {

constexpr Color kShadow{205, 205, 200, 255};
constexpr int kCircleSegments = 32;
constexpr int kTerrainCells = 40;  // per side of the drawn patch

// Where marks on the ground go: the plane z = 0, or the terrain's surface
// (lifted a hair so lines are not lost in its facets).
struct Ground {
  const Terrain& terrain;
  double lift = 0.0;
  Point3 at(Vec2 p) const {
    if (terrain.flat()) return {p.x, p.y, 0.0};
    return {p.x, p.y, sample_terrain(terrain, p.x, p.y).height + lift};
  }
};

Vec2 centre_of(const Project& p, const std::vector<LinkPose3>& bodies) {
  Vec2 c;
  double mass = 0.0;
  for (size_t i = 0; i < bodies.size(); ++i) {
    c = c + p.links[i].mass * Vec2{bodies[i].p[0], bodies[i].p[1]};
    mass += p.links[i].mass;
  }
  return mass > 0 ? (1.0 / mass) * c : c;
}

void add_ground_polyline(Scene& s, const OrbitProjection& cam, const Ground& ground, const std::vector<Vec2>& pts,
                         Color color, float width, bool closed, Color fill = {0, 0, 0, 0}) {
  Polyline line{{}, color, width, closed, fill};
  line.points.reserve(pts.size());
  for (Vec2 p : pts) {
    Vec2 q;
    if (cam.project(ground.at(p), q)) line.points.push_back(q);
  }
  if (line.points.size() > 1) s.polylines.push_back(std::move(line));
}

// Grid lines on the ground: straight on the plane, draped over the terrain.
void add_grid(Scene& s, const OrbitProjection& cam, const Ground& ground, Vec2 centre, double half) {
  const double step = grid_spacing(2.0 * half);
  const double x0 = std::ceil((centre.x - half) / step) * step, y0 = std::ceil((centre.y - half) / step) * step;
  const int pieces = ground.terrain.flat() ? 1 : kTerrainCells;
  auto line = [&](Vec2 a, Vec2 b) {
    std::vector<Vec2> pts;
    for (int k = 0; k <= pieces; ++k) pts.push_back(a + (double(k) / pieces) * (b - a));
    add_ground_polyline(s, cam, ground, pts, palette::grid, 1.0f, false);
  };
  for (double x = x0; x <= centre.x + half; x += step) line({x, centre.y - half}, {x, centre.y + half});
  for (double y = y0; y <= centre.y + half; y += step) line({centre.x - half, y}, {centre.x + half, y});
}

// A square bar of side `thick` from a to b, as a box mesh.
MeshPart strut(const Point3& a, const Point3& b, double thick, Color color) {
  const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  Link bar;
  bar.length = len;
  bar.width = bar.height = thick;
  // The bar's frame: x along a -> b, y horizontal across it, z = x cross y.
  LinkPose3 pose;
  pose.p = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
  const double x[3] = {d[0] / len, d[1] / len, d[2] / len};
  double y[3] = {-x[1], x[0], 0.0};
  double ny = std::sqrt(y[0] * y[0] + y[1] * y[1]);
  if (ny < 1e-9) y[0] = 1.0, y[1] = 0.0, ny = 1.0;
  for (double& v : y) v /= ny;
  const double z[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
  pose.R = {x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]};
  return link_box(bar, pose, color);
}

// The terrain around `centre` as a shaded height field (kTerrainCells^2
// quads, two triangles each, counter-clockwise from above).
MeshPart terrain_patch(const Terrain& t, Vec2 centre, double half) {
  MeshPart m;
  m.color = palette::terrain;
  const int n = kTerrainCells;
  const double cell = 2.0 * half / n;
  for (int r = 0; r <= n; ++r)
    for (int c = 0; c <= n; ++c) {
      const double x = centre.x - half + c * cell, y = centre.y - half + r * cell;
      m.vertices.push_back({x, y, sample_terrain(t, x, y).height});
    }
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const int a = r * (n + 1) + c, b = a + 1, d = a + n + 1, e = d + 1;
      m.triangles.push_back({a, b, e});
      m.triangles.push_back({a, e, d});
    }
  return m;
}

}  // namespace

MeshPart link_box(const Link& l, const LinkPose3& pose, Color color) {
  MeshPart m;
  m.color = color;
  const double hx = 0.5 * l.length, hy = 0.5 * l.width, hz = 0.5 * l.height;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back(pose.to_world({k & 1 ? hx : -hx, k & 2 ? hy : -hy, k & 4 ? hz : -hz}));
  // Corner k has bits (x, y, z); each face lists its corners counter-clockwise from outside.
  m.triangles = {{0, 2, 3}, {0, 3, 1},   // -z
                 {4, 5, 7}, {4, 7, 6},   // +z
                 {0, 1, 5}, {0, 5, 4},   // -y
                 {2, 6, 7}, {2, 7, 3},   // +y
                 {0, 4, 6}, {0, 6, 2},   // -x
                 {1, 3, 7}, {1, 7, 5}};  // +x
  return m;
}

std::vector<LinkPose3> upright_bodies(const Project& p, const std::vector<LinkPose>& poses) {
  SQUAMA_ASSERT(poses.size() == p.links.size(), "one pose per link");
  std::vector<LinkPose3> out;
  const bool stacked = first_hinge_with_height(p) != nullptr;  // links stand at their rest heights
  if (!stacked && p.terrain.flat()) {
    for (size_t i = 0; i < poses.size(); ++i) out.push_back(LinkPose3::from_planar(poses[i], 0.5 * p.links[i].height));
    return out;
  }
  // Each body upright at its rest heights, then (on terrain) tilted onto the
  // normal under its root and set on the surface there, as the simulator
  // places it at the start.
  const Topology topo = build_topology(p);
  const std::vector<double> z = rest_heights(p, topo);
  for (size_t i = 0; i < poses.size(); ++i) {
    const int body = topo.body_of_link[i];
    LinkPose3 q = LinkPose3::from_planar(poses[i], z[i] + root_height_above_ground(p, topo, body));
    if (!p.terrain.flat()) {
      const LinkPose& root = poses[topo.roots[body]];
      const std::array<double, 9> T = terrain_tilt(p.terrain, root.x, root.y);
      const double h = sample_terrain(p.terrain, root.x, root.y).height;
      const double d[3] = {q.p[0] - root.x, q.p[1] - root.y, q.p[2]};
      LinkPose3 t;
      for (int r = 0; r < 3; ++r) {
        t.p[r] = (r == 0 ? root.x : r == 1 ? root.y : h) + T[3 * r] * d[0] + T[3 * r + 1] * d[1] + T[3 * r + 2] * d[2];
        for (int c = 0; c < 3; ++c)
          t.R[3 * r + c] = T[3 * r] * q.R[c] + T[3 * r + 1] * q.R[3 + c] + T[3 * r + 2] * q.R[6 + c];
      }
      q = t;
    }
    out.push_back(q);
  }
  return out;
}

OrbitProjection robot3d_camera(const Project& p, const std::vector<LinkPose3>& bodies, const OrbitCamera& cam) {
  const Vec2 c = centre_of(p, bodies);
  const double z = p.terrain.flat() ? 0.0 : sample_terrain(p.terrain, c.x, c.y).height;  // follows it down a slope
  return OrbitProjection({c.x, c.y, z}, 0.75 * std::max(p.total_length(), 0.01), cam);
}

Scene robot3d_scene(const Project& p, const std::vector<LinkPose3>& bodies, const RobotOverlay& overlay,
                    const OrbitCamera& camera) {
  SQUAMA_ASSERT(bodies.size() == p.links.size(), "one transform per link");
  const OrbitProjection cam = robot3d_camera(p, bodies, camera);
  const Vec2 centre = centre_of(p, bodies);
  const double reach = 1.5 * std::max(p.total_length(), 0.01);
  Scene s;
  s.title = overlay.title;
  const Ground ground{p.terrain, 1e-3 * reach};
  // The terrain first, on its own (the robot stands on it, so it is never in
  // front), as filled polylines: they are drawn before the grid, shadows and
  // traces on it, and before the robot's facets.
  if (!p.terrain.flat()) {
    Scene snow;
    add_mesh_facets(snow, {terrain_patch(p.terrain, centre, reach)}, cam);
    for (const Triangle& t : snow.triangles) s.polylines.push_back({{t.a, t.b, t.c}, t.fill, 1.0f, true, t.fill});
  }
  add_grid(s, cam, ground, centre, reach);

  // Shadows: each link's bottom face dropped onto the ground.
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Link& l = p.links[i];
    std::vector<Vec2> foot;
    for (Vec2 c : {Vec2{-1, -1}, Vec2{1, -1}, Vec2{1, 1}, Vec2{-1, 1}}) {
      const Point3 w = bodies[i].to_world({0.5 * l.length * c.x, 0.5 * l.width * c.y, -0.5 * l.height});
      foot.push_back({w[0], w[1]});
    }
    add_ground_polyline(s, cam, ground, foot, kShadow, 1.0f, true, kShadow);
  }
  for (const auto& trace : overlay.traces)
    if (trace.size() > 1) add_ground_polyline(s, cam, ground, trace, palette::trace, 1.5f, false);
  for (const auto& trace : overlay.object_traces)
    if (trace.size() > 1)
      add_ground_polyline(s, cam, ground, trace, palette::object_outline, 2.0f, false);
  for (Vec2 t : overlay.targets) {
    std::vector<Vec2> ring;
    for (int k = 0; k < kCircleSegments; ++k) {
      const double a = 2.0 * kPi * k / kCircleSegments;
      ring.push_back(t + overlay.target_radius * Vec2{std::cos(a), std::sin(a)});
    }
    add_ground_polyline(s, cam, ground, ring, palette::target, 2.0f, true);
  }

  std::vector<MeshPart> boxes;
  for (size_t i = 0; i < bodies.size(); ++i) boxes.push_back(link_box(p.links[i], bodies[i], palette::link_fill));
  // Legs: a hinge with a height hangs from its parent's bottom face (or
  // stands on its top face) on an 8 mm strut, splayed out to the hinge when
  // it lies beyond the face.
  for (const Joint& j : p.joints) {
    const Link& pl = p.links[j.parent];
    const double face = std::copysign(0.5 * pl.height, j.parent_anchor_z);
    if (std::abs(j.parent_anchor_z) <= std::abs(face)) continue;
    const Point3 top{std::clamp(j.parent_anchor.x, -0.5 * pl.length, 0.5 * pl.length),
                     std::clamp(j.parent_anchor.y, -0.5 * pl.width, 0.5 * pl.width), face};
    const Point3 hinge{j.parent_anchor.x, j.parent_anchor.y, j.parent_anchor_z};
    boxes.push_back(strut(bodies[j.parent].to_world(top), bodies[j.parent].to_world(hinge), 0.008, palette::link_outline));
  }
  add_mesh_facets(s, boxes, cam);
  // The scale axis on each top face (link heading + design orientation).
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Link& l = p.links[i];
    const double d = i < p.design.orientation.size() ? p.design.orientation[i] : 0.0;
    const double top = 0.5 * l.height * 1.02;
    const Vec2 mid{0.25 * l.length, 0.0};
    const Vec2 half = 0.15 * l.length * Vec2{std::cos(d), std::sin(d)};
    Vec2 a, b;
    if (cam.project(bodies[i].to_world({mid.x - half.x, mid.y - half.y, top}), a) &&
        cam.project(bodies[i].to_world({mid.x + half.x, mid.y + half.y, top}), b))
      s.arrows.push_back({a, b, palette::scale_axis, 2.0f, 7.0f});
  }
  for (const ForceArrow& f : overlay.forces) {
    Vec2 a, b;
    if (cam.project_segment(ground.at(f.at), ground.at(f.at + overlay.metres_per_newton * f.force), a, b))
      s.arrows.push_back({a, b, palette::force});
  }

  const double h = cam.framing_half_size();
  s.extent = {{-h, -h}, {h, h}};
  if (!s.title.empty())
    s.labels.push_back({{-h + 0.06 * h, h - 0.06 * h}, s.title, palette::ink, Align::left, 14.0f});
  return s;
}

}  // namespace squama::scene
