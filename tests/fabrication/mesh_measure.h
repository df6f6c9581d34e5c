// Measurements taken from generated meshes alone, so tests check the geometry
// rather than the generator's own bookkeeping.
#pragma once

#include <vector>

#include "engine/util/vec2.h"
#include "fabrication/tri_mesh.h"

namespace squama::test {

// Direction (deg, in (-45, 45]) of the vertical walls inside a plate of the
// given outer size (mesh units), modulo 90 deg: the area-weighted circular
// mean of 4*theta over wall normals. Outer walls are excluded; the regular
// 24-gon walls of round holes cancel exactly in this moment.
double inner_wall_direction_deg(const fab::TriMesh& plate, double length, double width);

// A keyed slot as seen in a plate mesh (mesh units, plate's xy frame).
struct MeasuredSlot {
  Vec2 centre;               // centre of the hole's bounding box in its own wall frame
  double key_deg = 0.0;      // direction from the centre to its chamfer walls, [0, 360)
  std::vector<Vec2> outline; // convex hull of the hole's wall vertices, counter-clockwise
};

// The through holes of a plate at least `min_extent` across (slots, not screw
// holes): inner vertical walls grouped by shared vertices. Per hole: phi, the
// 4*theta wall direction (modulo 90 deg) of its own walls; the bounding box in
// the frame rotated by phi; its chamfer walls, those whose normals lie 45 deg
// off phi; key_deg, the direction from the box centre to their area centroid.
std::vector<MeasuredSlot> measure_keyed_slots(const fab::TriMesh& plate, double length, double width,
                                              double min_extent);

// Through holes of a closed, connected, orientable mesh: its genus (2 - chi) / 2.
int through_holes(const fab::TriMesh& mesh);

// Smallest difference of two angles (deg) modulo `period` (deg).
double angle_difference_deg(double a, double b, double period);

}  // namespace squama::test
