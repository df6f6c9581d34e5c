#include "fabrication/source_meshes.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/util/angles.h"
#include "fabrication/keyed_outline.h"
#include "fabrication/mesh_boolean.h"
#include "fabrication/mesh_primitives.h"

namespace squama::fab {

namespace {

constexpr int kTeeth = 4;
constexpr double kToothHeight = 1.5e-3;
constexpr double kPadHeight = 1.5e-3;
constexpr int kPadSegments = 32;
constexpr double kCutterOvershoot = 1e-3;  // cutters pass every face they do not cut

// Prisms removing the two +x corners of a length x width block beyond the key
// chamfer lines, from z0 to z1; the cutters' only faces inside the block lie
// on the chamfer planes.
TriMesh key_corner_cutters(double length, double width, double chamfer, double z0, double z1) {
  const double hx = length / 2, hy = width / 2, e = kCutterOvershoot;
  TriMesh cutters;
  for (double side : {1.0, -1.0}) {
    // Along the chamfer line past both sides of the block, then out around the corner.
    std::vector<Vec2> tri = {{hx - chamfer - e, hy + e}, {hx + e, hy - chamfer - e}, {hx + e, hy + e}};
    if (side < 0) {
      for (Vec2& p : tri) p.y = -p.y;
      std::swap(tri[0], tri[1]);  // the mirror image, counter-clockwise again
    }
    append(cutters, prism_mesh(tri, z0 - e, z1 + e));
  }
  return cutters;
}

// Point where the ray from the origin along `dir` leaves a convex
// counter-clockwise polygon containing the origin.
Vec2 ray_exit(const std::vector<Vec2>& polygon, Vec2 dir) {
  double t = 1e9;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i], e = polygon[(i + 1) % polygon.size()] - a;
    const Vec2 n{e.y, -e.x};  // outward normal
    if (dot(n, dir) > 1e-12) t = std::min(t, dot(n, a) / dot(n, dir));
  }
  return t * dir;
}

}  // namespace

TriMesh sawtooth_scale_mesh(double length, double width, const ChassisParams& params) {
  const double hp = params.plate_thickness, x0 = -length / 2, pitch = length / kTeeth;
  // Profile in (x, z), counter-clockwise: bottom, the +x end, then teeth back toward -x.
  std::vector<Vec2> profile = {{x0, 0}, {x0 + length, 0}, {x0 + length, hp}};
  for (int k = kTeeth - 1; k >= 0; --k) {
    const double xk = x0 + k * pitch;
    profile.push_back({xk, hp + kToothHeight});  // ramp rises toward -x
    if (k > 0) profile.push_back({xk, hp});      // vertical face looking toward -x
  }
  const TriMesh body = profile_extrusion_mesh(profile, -width / 2, width / 2);
  return mesh_difference(body, key_corner_cutters(length, width, params.key_chamfer, 0.0, hp + kToothHeight));
}

TriMesh pad_scale_mesh(double length, double width, const ChassisParams& params) {
  // One loft, no boolean: the keyed plug outline sampled on rays (the dome's
  // 32 directions plus the outline's corners), a flat shoulder at plate
  // height, then a quarter-ellipse dome sampled on the same rays.
  const double hp = params.plate_thickness, r = 0.45 * std::min(length, width);
  const std::vector<Vec2> outline = keyed_outline(length, width, params.key_chamfer);
  std::vector<double> angles;
  for (int k = 0; k < kPadSegments; ++k) angles.push_back(2.0 * kPi * k / kPadSegments);
  for (const Vec2& p : outline) angles.push_back(wrap_two_pi(std::atan2(p.y, p.x)));
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end(), [](double a, double b) { return b - a < 1e-9; }),
               angles.end());
  std::vector<Vec2> plug;
  for (double a : angles) plug.push_back(ray_exit(outline, {std::cos(a), std::sin(a)}));
  std::vector<LoftRing> rings = {{plug, 0.0}, {plug, hp}};
  for (double f : {0.0, 0.4, 0.7, 0.9, 1.0}) {
    const double rr = r * std::sqrt(1.0 - 0.75 * f * f);
    std::vector<Vec2> ring;
    for (double a : angles) ring.push_back({rr * std::cos(a), rr * std::sin(a)});
    rings.push_back({ring, hp + f * kPadHeight});
  }
  return loft_mesh(rings);
}

TriMesh servo_envelope_mesh() {
  // Nominal LX-16A: body 45 x 25 x 32 mm, output axis 12.5 mm from one end,
  // horn 20 mm across standing 4 mm proud of the body.
  const TriMesh body = box_mesh({-12.5e-3, -12.5e-3, 0.0}, {32.5e-3, 12.5e-3, 32e-3});
  const TriMesh horn = cylinder_mesh({0, 0}, 10e-3, 31.5e-3, 36e-3, 32);
  return mesh_union(body, horn);
}

std::vector<SourceMesh> source_meshes() {
  const ChassisParams params;
  return {{"scale_sawtooth.stl", sawtooth_scale_mesh(10e-3, 10e-3, params)},
          {"scale_pad.stl", pad_scale_mesh(10e-3, 10e-3, params)},
          {"servo_lx16a.stl", servo_envelope_mesh()}};
}

}  // namespace squama::fab
