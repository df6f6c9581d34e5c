#include "fabrication/print_plates.h"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>

#include "engine/util/user_error.h"

namespace squama::fab {

namespace {

struct Piece {
  std::string name;
  TriMesh mesh;  // turned if needed, bounding box at the origin corner
  int source = 0;
  Box3 box;  // the mesh's, from the origin
};

// The mesh with its bounding box's minimum corner at the origin.
TriMesh at_origin(const TriMesh& m) {
  const Box3 b = bounding_box(m);
  return transformed(m, 0.0, {-b.min[0], -b.min[1], -b.min[2]});
}

}  // namespace

std::vector<PrintPlate> arrange_plates(const std::vector<PrintedPart>& parts, double bed_x_mm,
                                       double bed_y_mm, double gap_mm) {
  const double usable_x = bed_x_mm - 2 * gap_mm, usable_y = bed_y_mm - 2 * gap_mm;
  std::vector<Piece> pieces;
  for (size_t i = 0; i < parts.size(); ++i) {
    const PrintedPart& p = parts[i];
    TriMesh m = at_origin(p.mesh);
    Box3 b = bounding_box(m);
    const double size_x = b.max[0], size_y = b.max[1];
    // Long side along x, unless only the other way fits.
    const bool turn = (b.max[1] > b.max[0] && b.max[1] <= usable_x) || b.max[0] > usable_x;
    if (turn) {
      m = at_origin(transformed(m, 0.5 * std::numbers::pi, {0, 0, 0}));
      b = bounding_box(m);
    }
    auto fits = [&](const Box3& box) {
      return box.max[0] <= usable_x + 1e-9 && box.max[1] <= usable_y + 1e-9;
    };
    if (!fits(b)) {  // along the bed's diagonal
      TriMesh diagonal =
          at_origin(transformed(at_origin(p.mesh), 0.25 * std::numbers::pi, {0, 0, 0}));
      const Box3 db = bounding_box(diagonal);
      if (fits(db)) {
        m = std::move(diagonal);
        b = db;
      }
    }
    if (!fits(b))
      throw UserError(fmt::format(
          "part '{}' is {:.1f} x {:.1f} mm and does not fit a {:.0f} x {:.0f} mm print "
          "bed with {:.0f} mm "
          "margins in either orientation or along its diagonal; give a larger bed (--bed-mm X Y)",
          p.name, size_x, size_y, bed_x_mm, bed_y_mm, gap_mm));
    for (int k = 1; k <= p.count; ++k)
      pieces.push_back(
          {p.count > 1 ? fmt::format("{}_{}", p.name, k) : p.name, m, static_cast<int>(i), b});
  }
  // Deepest first, ties in input order: rows fill with similar parts, deterministically.
  std::stable_sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) {
    return a.box.max[1] > b.box.max[1] + 1e-9;
  });
  std::vector<PrintPlate> plates;
  double x = 0.0, y = 0.0, row_depth = 0.0;
  auto new_plate = [&] {
    plates.emplace_back();
    x = y = row_depth = 0.0;
  };
  new_plate();
  for (Piece& p : pieces) {
    const Box3& b = p.box;
    if (x > 0.0 && x + b.max[0] > usable_x + 1e-9) {  // next row
      y += row_depth + gap_mm;
      x = row_depth = 0.0;
    }
    if (y > 0.0 && y + b.max[1] > usable_y + 1e-9) new_plate();
    plates.back().parts.push_back(
        {p.name, transformed(p.mesh, 0.0, {gap_mm + x, gap_mm + y, 0.0}), true});
    plates.back().source.push_back(p.source);
    x += b.max[0] + gap_mm;
    row_depth = std::max(row_depth, b.max[1]);
  }
  return plates;
}

}  // namespace squama::fab
