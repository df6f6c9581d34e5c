#include "fabrication/print_plates.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "fabrication/mesh_primitives.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

namespace {

bool overlap(const Box3& a, const Box3& b, double gap) {
  return a.min[0] < b.max[0] + gap - 1e-9 && b.min[0] < a.max[0] + gap - 1e-9 &&
         a.min[1] < b.max[1] + gap - 1e-9 && b.min[1] < a.max[1] + gap - 1e-9;
}

}  // namespace

TEST_CASE(
    "print plates: every copy lands once, inside the bed's margins, flat, apart from the others") {
  // Six 100 x 20 mm plates and 60 scales of 10 x 10 mm on a 120 x 100 mm bed.
  const std::vector<PrintedPart> parts = {{"plate", box_mesh({-50, -10, 0}, {50, 10, 3}), 6},
                                          {"scale", box_mesh({-5, -5, -1.5}, {5, 5, 3}), 60}};
  const double bed_x = 120, bed_y = 100, gap = 5;
  const std::vector<PrintPlate> plates = arrange_plates(parts, bed_x, bed_y, gap);
  std::map<std::string, int> seen;
  std::map<int, int> per_source;
  for (const PrintPlate& p : plates) {
    REQUIRE(p.parts.size() == p.source.size());
    for (size_t i = 0; i < p.parts.size(); ++i) {
      const Box3 b = bounding_box(p.parts[i].mesh);
      INFO(p.parts[i].name);
      CHECK(b.min[0] >= gap - 1e-9);
      CHECK(b.min[1] >= gap - 1e-9);
      CHECK(b.max[0] <= bed_x - gap + 1e-9);
      CHECK(b.max[1] <= bed_y - gap + 1e-9);
      CHECK(b.min[2] == Approx(0.0).margin(1e-12));
      CHECK(p.parts[i].printable);
      CHECK(signed_volume(p.parts[i].mesh) == Approx(signed_volume(parts[p.source[i]].mesh)));
      for (size_t j = 0; j < i; ++j) CHECK_FALSE(overlap(b, bounding_box(p.parts[j].mesh), gap));
      ++seen[p.parts[i].name];
      ++per_source[p.source[i]];
    }
  }
  CHECK(per_source[0] == 6);
  CHECK(per_source[1] == 60);
  CHECK(seen.size() == 66);  // every copy named apart: plate_1..6, scale_1..60
  CHECK(seen.count("plate_6"));
  CHECK(seen.count("scale_60"));
  // 20 mm rows of 100 mm plates: four rows fit 90 mm, so the plates take two beds.
  CHECK(plates.size() >= 2);
}

TEST_CASE(
    "print plates: a part turns a quarter when only that fits, and one that never fits is an error "
    "naming it") {
  const std::vector<PrintedPart> tall = {{"tall", box_mesh({0, 0, 0}, {20, 150, 3}), 1}};
  const std::vector<PrintPlate> plates = arrange_plates(tall, 200, 100, 5);
  REQUIRE(plates.size() == 1);
  const Box3 b = bounding_box(plates[0].parts[0].mesh);
  CHECK(b.max[0] - b.min[0] == Approx(150));
  CHECK(b.max[1] - b.min[1] == Approx(20));
  const std::vector<PrintedPart> huge = {{"huge_chassis", box_mesh({0, 0, 0}, {300, 30, 3}), 1}};
  CHECK_THAT(test::error_of([&] { arrange_plates(huge, 220, 220, 5); }),
             Catch::Contains("part 'huge_chassis' is 300.0 x 30.0 mm") &&
                 Catch::Contains("220 x 220 mm print bed") && Catch::Contains("--bed-mm"));
}

TEST_CASE(
    "print plates: a part longer than the bed but not its diagonal lies across it, inside the "
    "margins") {
  // A 240 x 40 mm ski board on a 220 x 220 mm bed: 198 mm square turned an eighth.
  const std::vector<PrintedPart> board = {{"board", box_mesh({-120, -20, 0}, {120, 20, 3}), 1}};
  const std::vector<PrintPlate> plates = arrange_plates(board, 220, 220, 5);
  REQUIRE(plates.size() == 1);
  const Box3 b = bounding_box(plates[0].parts[0].mesh);
  CHECK(b.min[0] >= 5 - 1e-9);
  CHECK(b.min[1] >= 5 - 1e-9);
  CHECK(b.max[0] <= 215 + 1e-9);
  CHECK(b.max[1] <= 215 + 1e-9);
  CHECK(b.max[0] - b.min[0] == Approx(280 / std::sqrt(2.0)));
  CHECK(signed_volume(plates[0].parts[0].mesh) == Approx(240 * 40 * 3));
}
