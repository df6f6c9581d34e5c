// The ground under a contact-mode robot: a plane tilted by `slope` toward
// `downhill`, plus optional relief (a height-field grid, bilinear, or a
// seeded smooth noise). SI units; the flat default is the plane z = 0, on
// which contact mode behaves exactly as without a [terrain] section.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/util/default_equality.h"
#include "engine/util/vec2.h"

namespace squama {

enum class Relief { none, grid, noise };

struct Terrain {
  double slope = 0.0;     // rad, in [0, pi/2): the plane's tilt
  double downhill = 0.0;  // rad: world direction (from +x) the plane falls toward
  Relief relief = Relief::none;
  // grid: heights[r * cols + c] at (origin.x + c * cell, origin.y + r * cell),
  // bilinear between nodes, the edge values held outside.
  int rows = 0, cols = 0;
  double cell = 0.0;            // m
  Vec2 origin;                  // m
  std::vector<double> heights;  // m
  // noise: a sum of kNoiseWaves sinusoids of this wavelength in seeded
  // directions and phases, peak height about `amplitude`.
  double amplitude = 0.0;   // m
  double wavelength = 1.0;  // m
  std::uint64_t seed = 1;
  int line = 0;  // of [terrain] in the project file

  bool flat() const { return slope == 0.0 && relief == Relief::none; }

  SQUAMA_DEFAULT_EQUALITY(Terrain);
};

inline constexpr int kNoiseWaves = 6;

struct TerrainSample {
  double height = 0.0;  // m
  double dhdx = 0.0, dhdy = 0.0;
};

TerrainSample sample_terrain(const Terrain& t, double x, double y);

// The upward unit normal for a sample: (-dh/dx, -dh/dy, 1) normalized.
void terrain_normal(const TerrainSample& s, double n[3]);

// The rotation (row-major 3 x 3) turning +z onto the terrain normal at
// (x, y) by the shortest arc: the tilt of a body resting there.
std::array<double, 9> terrain_tilt(const Terrain& t, double x, double y);

}  // namespace squama
