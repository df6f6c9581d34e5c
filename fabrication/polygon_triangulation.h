// Triangulates a simple polygon (no holes) by ear clipping.
#pragma once

#include <array>
#include <vector>

#include "engine/util/vec2.h"

namespace squama::fab {

// `outline` is simple and counter-clockwise, with no three consecutive
// vertices collinear (the result would hold T-junctions); returns n-2 counter-clockwise
// triangles as indices into it. InternalError when the outline is not simple.
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Vec2>& outline);

// Twice the signed area (positive for counter-clockwise).
double twice_signed_area(const std::vector<Vec2>& outline);

}  // namespace squama::fab
