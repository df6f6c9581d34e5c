// Measurements taken from generated meshes alone, so tests check the geometry
// rather than the generator's own bookkeeping.
#pragma once

#include "fabrication/tri_mesh.h"

namespace squama::test {

// Direction (deg, in (-45, 45]) of the vertical walls inside a plate of the
// given outer size (mesh units), modulo 90 deg: the area-weighted circular
// mean of 4*theta over wall normals. Outer walls are excluded; the regular
// 24-gon walls of round holes cancel exactly in this moment.
double inner_wall_direction_deg(const fab::TriMesh& plate, double length, double width);

// Through holes of a closed, connected, orientable mesh: its genus (2 - chi) / 2.
int through_holes(const fab::TriMesh& mesh);

// Smallest difference of two angles (deg) modulo `period` (deg).
double angle_difference_deg(double a, double b, double period);

}  // namespace squama::test
