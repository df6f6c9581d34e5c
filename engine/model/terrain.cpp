#include "engine/model/terrain.h"

#include <algorithm>
#include <cmath>

#include "engine/util/rng.h"

namespace squama {

namespace {

constexpr double kTwoPi = 6.283185307179586;

void add_grid(const Terrain& t, double x, double y, TerrainSample& s) {
  const double u = std::clamp((x - t.origin.x) / t.cell, 0.0, t.cols - 1.0);
  const double v = std::clamp((y - t.origin.y) / t.cell, 0.0, t.rows - 1.0);
  const int c = std::min(static_cast<int>(u), t.cols - 2),
            r = std::min(static_cast<int>(v), t.rows - 2);
  const double fu = u - c, fv = v - r;
  auto h = [&](int rr, int cc) { return t.heights[static_cast<size_t>(rr) * t.cols + cc]; };
  const double h00 = h(r, c), h01 = h(r, c + 1), h10 = h(r + 1, c), h11 = h(r + 1, c + 1);
  s.height += (1 - fv) * ((1 - fu) * h00 + fu * h01) + fv * ((1 - fu) * h10 + fu * h11);
  // Outside the grid the height is held: no slope across the clamped axis.
  const bool in_x = (x - t.origin.x) / t.cell > 0 && (x - t.origin.x) / t.cell < t.cols - 1;
  const bool in_y = (y - t.origin.y) / t.cell > 0 && (y - t.origin.y) / t.cell < t.rows - 1;
  if (in_x) s.dhdx += ((1 - fv) * (h01 - h00) + fv * (h11 - h10)) / t.cell;
  if (in_y) s.dhdy += ((1 - fu) * (h10 - h00) + fu * (h11 - h01)) / t.cell;
}

void add_noise(const Terrain& t, double x, double y, TerrainSample& s) {
  Rng rng(t.seed);
  const double k = kTwoPi / t.wavelength;
  const double a = t.amplitude / std::sqrt(kNoiseWaves / 2.0);  // about `amplitude` at its peaks
  for (int i = 0; i < kNoiseWaves; ++i) {
    const double dir = kTwoPi * rng.uniform(), phase = kTwoPi * rng.uniform();
    const double cx = std::cos(dir), cy = std::sin(dir);
    const double arg = k * (cx * x + cy * y) + phase;
    s.height += a * std::sin(arg);
    s.dhdx += a * k * cx * std::cos(arg);
    s.dhdy += a * k * cy * std::cos(arg);
  }
}

}  // namespace

TerrainSample sample_terrain(const Terrain& t, double x, double y) {
  TerrainSample s;
  if (t.slope != 0.0) {
    const double g = std::tan(t.slope), cx = std::cos(t.downhill), cy = std::sin(t.downhill);
    s.height = -g * (cx * x + cy * y);
    s.dhdx = -g * cx;
    s.dhdy = -g * cy;
  }
  if (t.relief == Relief::grid) add_grid(t, x, y, s);
  if (t.relief == Relief::noise) add_noise(t, x, y, s);
  return s;
}

void terrain_normal(const TerrainSample& s, double n[3]) {
  const double len = std::sqrt(s.dhdx * s.dhdx + s.dhdy * s.dhdy + 1.0);
  n[0] = -s.dhdx / len;
  n[1] = -s.dhdy / len;
  n[2] = 1.0 / len;
}

std::array<double, 9> terrain_tilt(const Terrain& t, double x, double y) {
  double n[3];
  terrain_normal(sample_terrain(t, x, y), n);
  // Rodrigues about k = z x n / |z x n| by the angle whose cosine is n_z:
  // R = c I + s [k]x + (1 - c) k k^T, with s k = z x n = (-n_y, n_x, 0).
  const double c = n[2], sx = -n[1], sy = n[0];
  const double s2 = sx * sx + sy * sy;
  const double f = s2 > 1e-24 ? (1.0 - c) / s2 : 0.0;  // (1 - c) / s^2, for k k^T from (s k)(s k)^T
  return {c + f * sx * sx, f * sx * sy, sy, f * sx * sy, c + f * sy * sy, -sx, -sy, sx, c};
}

}  // namespace squama
