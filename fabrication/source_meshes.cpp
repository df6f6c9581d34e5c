#include "fabrication/source_meshes.h"

#include <algorithm>
#include <cmath>

#include "engine/util/angles.h"
#include "fabrication/mesh_boolean.h"
#include "fabrication/mesh_primitives.h"

namespace squama::fab {

namespace {

constexpr int kTeeth = 4;
constexpr double kToothHeight = 1.5e-3;
constexpr double kPadHeight = 1.5e-3;
constexpr int kPadSegments = 32;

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
  return profile_extrusion_mesh(profile, -width / 2, width / 2);
}

TriMesh pad_scale_mesh(double length, double width, const ChassisParams& params) {
  // One loft, no boolean: the plug's rectangle sampled on the rays of the dome's
  // circle points, a flat shoulder at plate height, then a quarter-ellipse dome.
  const double hp = params.plate_thickness, r = 0.45 * std::min(length, width);
  std::vector<Vec2> plug;
  for (const Vec2& d : circle_points({0, 0}, 1.0, kPadSegments)) {
    const double sx = std::abs(d.x) > 1e-12 ? (length / 2) / std::abs(d.x) : 1e9;
    const double sy = std::abs(d.y) > 1e-12 ? (width / 2) / std::abs(d.y) : 1e9;
    plug.push_back(std::min(sx, sy) * d);
  }
  std::vector<LoftRing> rings = {{plug, 0.0}, {plug, hp}};
  for (double f : {0.0, 0.4, 0.7, 0.9, 1.0}) {
    const double rr = r * std::sqrt(1.0 - 0.75 * f * f);
    rings.push_back({circle_points({0, 0}, rr, kPadSegments), hp + f * kPadHeight});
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
