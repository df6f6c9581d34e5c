#include "fabrication/fabricate.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "fabrication/keyed_outline.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

namespace {

struct Fabricated {
  ScaleLibrary scales = ScaleLibrary::load(test::source_dir() / "scales");
  Project project = read_project(test::project_path("three_link_spin.toml").string(), scales);
  FabricationResult result = fabricate(project, scales, project.design.orientation, {});
};

const Fabricated& fabricated() {
  static const Fabricated f;
  return f;
}

}  // namespace

TEST_CASE(
    "fabricate: the BOM's volumes, areas and triangle counts are those of the meshes it writes") {
  const FabricationResult& r = fabricated().result;
  const Project& p = fabricated().project;
  REQUIRE(r.chassis_mm.size() == p.links.size());
  for (size_t i = 0; i < p.links.size(); ++i) {
    const auto it = std::find_if(r.bom.parts.begin(), r.bom.parts.end(),
                                 [&](const BomPart& b) { return b.name == p.links[i].name + "_chassis"; });
    REQUIRE(it != r.bom.parts.end());
    const BomPart& part = *it;
    CHECK(part.kind == "chassis");
    CHECK(part.volume_mm3 == Approx(signed_volume(r.chassis_mm[i])));
    CHECK(part.printed_area_mm2 == Approx(projected_top_area(r.chassis_mm[i])));
    CHECK(part.triangles == static_cast<int>(r.chassis_mm[i].triangles.size()));
    CHECK(r.bom.links[i].slots == static_cast<int>(r.layouts[i].slots.size()));
    CHECK(r.bom.links[i].orientation_deg ==
          Approx(rad_to_deg(p.design.orientation[i])).margin(1e-6));
    // The ballast makes up the project's link mass.
    const BomLink& l = r.bom.links[i];
    CHECK(l.printed_mass_g > 0.0);
    CHECK(l.printed_mass_g + l.servo_mass_g + l.ballast_g == Approx(p.links[i].mass * 1e3));
    CHECK(l.bay_volume_mm3 > 0.0);
  }
  // One scale part, counted once per slot on every link that carries it.
  int slots = 0;
  for (const ChassisLayout& lay : r.layouts) slots += static_cast<int>(lay.slots.size());
  const auto scale = std::find_if(r.bom.parts.begin(), r.bom.parts.end(),
                                  [](const BomPart& b) { return b.kind == "scale"; });
  REQUIRE(scale != r.bom.parts.end());
  CHECK(scale->count == slots);
  CHECK(r.bom.servos.size() == p.joints.size());
  CHECK(r.bom.printed_volume_mm3() > 0.0);
}

TEST_CASE(
    "fabricate: it produces one STL per stack part, adapter and scale type, the 3MF and the BOM, "
    "timed per link") {
  const FabricationResult& r = fabricated().result;
  std::set<std::string> files;
  for (const auto& [rel, bytes] : r.files) {
    CHECK_FALSE(bytes.empty());
    CHECK(files.insert(rel).second);  // no file twice
  }
  for (const Link& l : fabricated().project.links)
    for (const char* part : {"chassis", "bottom_panel", "body", "upper_panel", "top_cover"})
      CHECK(files.count("stl/" + l.name + "_" + part + ".stl"));
  for (const Joint& j : fabricated().project.joints) CHECK(files.count("stl/" + j.name + "_horn_adapter.stl"));
  CHECK(files.count("stl/rearward.stl"));
  CHECK(files.count("assembly.3mf"));
  CHECK(files.count("bom.json"));
  CHECK(files.count("bom.md"));
  REQUIRE(r.timing.size() == fabricated().project.links.size());
  for (const LinkTiming& t : r.timing) CHECK(t.seconds > 0.0);
  CHECK(r.total_seconds >= r.timing.front().seconds);
}

TEST_CASE("fabricate: a new output directory appears complete, with no staging directory left") {
  const auto out = test::temp_dir("fabricate_fresh") / "robot";
  write_fabrication(fabricated().result, out);
  for (const auto& [rel, bytes] : fabricated().result.files) CHECK(read_file(out / rel) == bytes);
  for (const auto& e : std::filesystem::directory_iterator(out.parent_path()))
    CHECK(e.path().filename() == "robot");
}

TEST_CASE("fabricate: into an existing directory each file is replaced and other files are kept") {
  const auto out = test::temp_dir("fabricate_existing");
  write_file_atomic(out / "notes.txt", "mine");
  write_file_atomic(out / "bom.json", "stale");
  write_fabrication(fabricated().result, out);
  CHECK(read_file(out / "notes.txt") == "mine");
  CHECK(read_file(out / "bom.json") != "stale");
}

TEST_CASE("fabricate: an output path that is a file is a user error naming it") {
  const auto file = test::temp_dir("fabricate_onto_file") / "plain";
  write_file_atomic(file, "x");
  CHECK_THAT(test::error_of([&] { write_fabrication(fabricated().result, file); }),
             Catch::Contains("plain: exists and is not a directory"));
}

TEST_CASE(
    "fabricate: the BOM puts the printed contact patch beside the simulated one, a middle link cut clear of two "
    "joints has the smaller gyration") {
  const ScaleLibrary scales = ScaleLibrary::load(test::source_dir() / "scales");
  const Project p = read_project(test::project_path("robot_s_nav.toml").string(), scales);
  const FabricationResult r = fabricate(p, scales, p.design.orientation, {});
  for (size_t i = 0; i < p.links.size(); ++i) {
    const BomLink& l = r.bom.links[i];
    INFO("link " << l.name);
    // Planar mode presses two Gauss points at +-L/(2 sqrt 3).
    CHECK(l.simulated_gyration_mm == Approx(p.links[i].length * 1e3 / (2 * std::sqrt(3.0))));
    CHECK(l.patch_fraction > 0.0);
    CHECK(l.patch_fraction < 1.0);
    CHECK(inside_convex(r.plan.links[i].outline, 1e-3 * Vec2{l.patch_centroid_x_mm, l.patch_centroid_y_mm}, 0.0));
  }
  const BomLink& mid = r.bom.links[2];
  CHECK(mid.patch_gyration_mm < 0.8 * mid.simulated_gyration_mm);
}
