// What every fabricated robot shares (fabrication/part_files.h): file names,
// screw lengths, and the printed parts' files and BOM rows.
#include "fabrication/part_files.h"

#include <catch2/catch.hpp>

#include "engine/parsing/project_reader.h"
#include "fabrication/mesh_primitives.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

TEST_CASE(
    "part files: names become file names, and a screw is the longest stock M2 that stays in and "
    "bites") {
  CHECK(file_stem("left leg/2") == "left_leg_2");
  CHECK(file_stem("hip_left.v2-a") == "hip_left.v2-a");
  // Through 7 mm into a 3 mm tapped chassis: 5.5 to 7 mm long, so 6 mm.
  CHECK(screw_name(7.0, 3.0) == "M2 x 6 mm screw");
  CHECK(screw_name(10.0, 3.0) == "M2 x 10 mm screw");
  // 48 mm: no stock length between 46.5 and 48 mm; a rod through it with a nut.
  CHECK(screw_name(48.0, 3.0) == "M2 threaded rod cut to 50 mm, with a nut on top");
}

TEST_CASE(
    "part files: each part is written once in millimetres, flat on the bed, with its BOM row, two "
    "of one name is an error at its line") {
  const ScaleLibrary scales = ScaleLibrary::load(test::source_dir() / "scales");
  const Project p = read_project(test::project_path("ski.toml").string(), scales);
  FabricationResult r;
  PartFiles files(p, r);
  // A 20 x 10 x 4 mm block hanging below z = 0, as a part sits in the robot.
  const TriMesh block = box_mesh({0, 0, -0.010}, {0.020, 0.010, -0.006});
  const double mm3 = files.add("block", "leg", block, false, 7);
  CHECK(mm3 == Approx(20 * 10 * 4));
  REQUIRE(r.files.size() == 1);
  CHECK(r.files[0].first == "stl/block.stl");
  REQUIRE(r.bom.parts.size() == 1);
  CHECK(r.bom.parts[0].kind == "leg");
  CHECK(r.bom.parts[0].volume_mm3 == Approx(800));
  CHECK(r.bom.parts[0].printed_area_mm2 == Approx(200));
  const Box3 b = bounding_box(files.print_mesh(0));
  CHECK(b.min[2] == Approx(0.0).margin(1e-9));
  CHECK(b.max[2] == Approx(4.0));
  files.set_last_count(3);
  CHECK(r.bom.parts[0].count == 3);
  CHECK_THAT(test::error_of([&] { files.add("block", "leg", block, true, 12); }),
             Catch::Contains(p.source_file + ":12") && Catch::Contains("block.stl collides"));
}
