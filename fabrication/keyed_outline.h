// The keyed outline shared by scale plugs and chassis slots: the footprint
// rectangle with its two +x corners chamfered at 45 deg, so the outline points
// along the scale's principal axis (+x) like an arrow head. A plug rotated by
// 90, 180 or 270 deg puts an unchamfered corner where the slot has material,
// so each scale fits its slot in exactly one orientation. The outline is
// mirror-symmetric about the principal axis; flipping a part over that axis
// changes nothing. Coordinates in the caller's units.
#pragma once

#include <vector>

#include "engine/util/vec2.h"

namespace squama::fab {

// Convex hexagon, counter-clockwise, centred on the origin, `length` along +x,
// both +x corners cut by a 45 deg chamfer whose legs are `chamfer` long
// (0 < chamfer < min(length, width / 2), asserted).
std::vector<Vec2> keyed_outline(double length, double width, double chamfer);

// The chamfer leg of the outline offset outward by `clearance` on every side
// (a slot around a plug with legs `plug_chamfer`): the chamfer face moves by
// the clearance too, so the gap is uniform.
double offset_chamfer(double plug_chamfer, double clearance);

// `outline` rotated by `angle` (rad) about the origin, then moved to `centre`.
std::vector<Vec2> placed_outline(const std::vector<Vec2>& outline, Vec2 centre, double angle);

// For a convex counter-clockwise polygon: whether `p` lies inside or within
// `tol` outside it, and the distance from `p` to it (0 inside).
bool inside_convex(const std::vector<Vec2>& polygon, Vec2 p, double tol);
double distance_to_convex(const std::vector<Vec2>& polygon, Vec2 p);

// Whether `points` holds `p`, to within 1e-9 m: the same screw or hole
// position reached along two routes.
bool contains_point(const std::vector<Vec2>& points, Vec2 p);

}  // namespace squama::fab
