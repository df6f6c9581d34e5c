// Print plates: every printed part, as many copies as the robot needs, laid
// out on beds of a given size so a slicer prints them without arranging
// (plates/plate_<k>.3mf). Shelf packing of the parts' bounding boxes, tallest
// rows first; a part turns a quarter when that is what makes it fit, or an
// eighth when only the bed's diagonal holds it (a long ski board).
#pragma once

#include <string>
#include <vector>

#include "fabrication/three_mf.h"
#include "fabrication/tri_mesh.h"

namespace squama::fab {

struct PrintedPart {
  std::string name;  // copies are named <name>_<k> when count > 1
  TriMesh mesh;      // mm, in its print orientation (flat on z = min z)
  int count = 1;
};

struct PrintPlate {
  std::vector<ThreeMfPart> parts;  // mm, on [0, bed_x] x [0, bed_y], z from 0
  std::vector<int> source;         // per part: its index in arrange_plates' input
};

// Throws UserError naming the part when one does not fit the bed in either
// orientation or along its diagonal. Sizes in millimetres.
std::vector<PrintPlate> arrange_plates(const std::vector<PrintedPart>& parts, double bed_x_mm,
                                       double bed_y_mm, double gap_mm);

}  // namespace squama::fab
