#include "engine/scene/robot3d_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/scene/palette.h"
#include "engine/util/angles.h"
#include "engine/util/check.h"

namespace squama::scene {

namespace {

constexpr Color kShadow{205, 205, 200, 255};
constexpr int kCircleSegments = 32;

Point3 on_ground(Vec2 p) { return {p.x, p.y, 0.0}; }

Vec2 centre_of(const Project& p, const std::vector<LinkPose3>& bodies) {
  Vec2 c;
  double mass = 0.0;
  for (size_t i = 0; i < bodies.size(); ++i) {
    c = c + p.links[i].mass * Vec2{bodies[i].p[0], bodies[i].p[1]};
    mass += p.links[i].mass;
  }
  return mass > 0 ? (1.0 / mass) * c : c;
}

void add_segment(Scene& s, const OrbitProjection& cam, const Point3& a, const Point3& b, Color color,
                 float width) {
  Vec2 qa, qb;
  if (cam.project_segment(a, b, qa, qb)) s.polylines.push_back({{qa, qb}, color, width});
}

void add_ground_polyline(Scene& s, const OrbitProjection& cam, const std::vector<Vec2>& pts, Color color,
                         float width, bool closed, Color fill = {0, 0, 0, 0}) {
  Polyline line{{}, color, width, closed, fill};
  line.points.reserve(pts.size());
  for (Vec2 p : pts) {
    Vec2 q;
    if (cam.project(on_ground(p), q)) line.points.push_back(q);
  }
  if (line.points.size() > 1) s.polylines.push_back(std::move(line));
}

void add_grid(Scene& s, const OrbitProjection& cam, Vec2 centre, double half) {
  const double step = grid_spacing(2.0 * half);
  const double x0 = std::ceil((centre.x - half) / step) * step, y0 = std::ceil((centre.y - half) / step) * step;
  for (double x = x0; x <= centre.x + half; x += step)
    add_segment(s, cam, {x, centre.y - half, 0}, {x, centre.y + half, 0}, palette::grid, 1.0f);
  for (double y = y0; y <= centre.y + half; y += step)
    add_segment(s, cam, {centre.x - half, y, 0}, {centre.x + half, y, 0}, palette::grid, 1.0f);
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
  for (size_t i = 0; i < poses.size(); ++i) out.push_back(LinkPose3::from_planar(poses[i], 0.5 * p.links[i].height));
  return out;
}

OrbitProjection robot3d_camera(const Project& p, const std::vector<LinkPose3>& bodies, const OrbitCamera& cam) {
  const Vec2 c = centre_of(p, bodies);
  return OrbitProjection({c.x, c.y, 0.0}, 0.75 * std::max(p.total_length(), 0.01), cam);
}

Scene robot3d_scene(const Project& p, const std::vector<LinkPose3>& bodies, const RobotOverlay& overlay,
                    const OrbitCamera& camera) {
  SQUAMA_ASSERT(bodies.size() == p.links.size(), "one transform per link");
  const OrbitProjection cam = robot3d_camera(p, bodies, camera);
  const Vec2 centre = centre_of(p, bodies);
  const double reach = 1.5 * std::max(p.total_length(), 0.01);
  Scene s;
  s.title = overlay.title;
  add_grid(s, cam, centre, reach);

  // Shadows: each link's bottom face dropped onto the ground.
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Link& l = p.links[i];
    std::vector<Vec2> foot;
    for (Vec2 c : {Vec2{-1, -1}, Vec2{1, -1}, Vec2{1, 1}, Vec2{-1, 1}}) {
      const Point3 w = bodies[i].to_world({0.5 * l.length * c.x, 0.5 * l.width * c.y, -0.5 * l.height});
      foot.push_back({w[0], w[1]});
    }
    add_ground_polyline(s, cam, foot, kShadow, 1.0f, true, kShadow);
  }
  for (const auto& trace : overlay.traces)
    if (trace.size() > 1) add_ground_polyline(s, cam, trace, palette::trace, 1.5f, false);
  for (Vec2 t : overlay.targets) {
    std::vector<Vec2> ring;
    for (int k = 0; k < kCircleSegments; ++k) {
      const double a = 2.0 * kPi * k / kCircleSegments;
      ring.push_back(t + overlay.target_radius * Vec2{std::cos(a), std::sin(a)});
    }
    add_ground_polyline(s, cam, ring, palette::target, 2.0f, true);
  }

  std::vector<MeshPart> boxes;
  for (size_t i = 0; i < bodies.size(); ++i) boxes.push_back(link_box(p.links[i], bodies[i], palette::link_fill));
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
    if (cam.project_segment(on_ground(f.at), on_ground(f.at + overlay.metres_per_newton * f.force), a, b))
      s.arrows.push_back({a, b, palette::force});
  }

  const double h = cam.framing_half_size();
  s.extent = {{-h, -h}, {h, h}};
  if (!s.title.empty())
    s.labels.push_back({{-h + 0.06 * h, h - 0.06 * h}, s.title, palette::ink, Align::left, 14.0f});
  return s;
}

}  // namespace squama::scene
