// fabricate() on a robot on legs (fabrication/legged_fabrication.h): the
// ski robot's files, bill of materials and assembly.
#include "fabrication/legged_fabrication.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <string>

#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

TEST_CASE(
    "legged fabrication: the ski robot gets a body, a leg and retainer per hip, two boards and "
    "their "
    "scales, one servo per leg") {
  const ScaleLibrary scales = ScaleLibrary::load(test::source_dir() / "scales");
  const Project p = read_project(test::project_path("ski.toml").string(), scales);
  const FabricationResult r = fabricate(p, scales, p.design.orientation, {});
  std::set<std::string> files;
  for (const auto& [rel, bytes] : r.files) {
    CHECK_FALSE(bytes.empty());
    files.insert(rel);
  }
  for (const char* f :
       {"stl/body_body.stl", "stl/body_lid.stl", "stl/hip_left_leg.stl",
        "stl/hip_left_retainer.stl", "stl/hip_right_leg.stl", "stl/ski_left_chassis.stl",
        "stl/ski_left_top_cover.stl", "stl/ski_right_chassis.stl", "stl/directional.stl",
        "assembly.3mf", "bom.json", "bom.md"})
    CHECK(files.count(f));
  REQUIRE(r.bom.links.size() == 3);
  CHECK(r.bom.links[0].servo_mass_g == Approx(2 * 52.0));
  for (int i : {1, 2}) {
    CHECK(r.bom.links[i].slots > 10);
    CHECK(r.bom.links[i].orientation_deg ==
          Approx(rad_to_deg(p.design.orientation[i])).margin(1e-6));
  }
  CHECK(r.bom.servos.size() == 2);
  int servos = 0, scales_placed = 0;
  double lowest = 1e9;
  for (const NamedMesh& m : r.assembly) {
    servos += m.name.rfind("servo_", 0) == 0;
    scales_placed += m.name.find("_scale_") != std::string::npos;
    if (m.name.find("_chassis") != std::string::npos)
      lowest = std::min(lowest, bounding_box(m.mesh).min[2]);
  }
  CHECK(servos == 2);
  CHECK(scales_placed == r.bom.links[1].slots + r.bom.links[2].slots);
  CHECK(lowest == Approx(0.0).margin(1e-6));  // the assembly stands on its boards
}
