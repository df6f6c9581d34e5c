#include "fabrication/fabrication_preview.h"

#include <catch2/catch.hpp>

#include <set>
#include <tuple>

#include "engine/parsing/project_reader.h"
#include "engine/util/atomic_file.h"
#include "fabrication/fabricate.h"
#include "fabrication/mesh_primitives.h"
#include "fabrication/stl_binary.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

TEST_CASE("fabrication preview: part kinds follow fabricate's names and get distinct colours") {
  CHECK(part_kind("head_chassis") == PartKind::chassis);
  CHECK(part_kind("head_scale_12") == PartKind::scale);
  CHECK(part_kind("servo_j1") == PartKind::servo);
  CHECK(part_kind("bracket") == PartKind::other);
  const std::set<std::tuple<int, int, int>> colours = {
      {part_color(PartKind::chassis).r, part_color(PartKind::chassis).g,
       part_color(PartKind::chassis).b},
      {part_color(PartKind::scale).r, part_color(PartKind::scale).g, part_color(PartKind::scale).b},
      {part_color(PartKind::servo).r, part_color(PartKind::servo).g,
       part_color(PartKind::servo).b}};
  CHECK(colours.size() == 3);
}

TEST_CASE(
    "fabrication preview: a fabricate folder reads back with the assembly's names restored from "
    "bom.json") {
  const ScaleLibrary scales = ScaleLibrary::load(test::source_dir() / "scales");
  const Project p = read_project(test::project_path("three_link_spin.toml").string(), scales);
  const FabricationResult r = fabricate(p, scales, p.design.orientation, {});
  const auto dir = test::temp_dir("preview_dir") / "out";
  write_fabrication(r, dir);
  const std::vector<NamedMesh> parts = read_fabrication_dir(dir);
  REQUIRE(parts.size() == r.assembly.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    CHECK(parts[i].name == r.assembly[i].name);
    CHECK(parts[i].mesh.triangles.size() == r.assembly[i].mesh.triangles.size());
  }
  const std::vector<scene::MeshPart> shown = preview_parts(parts);
  REQUIRE(shown.size() == parts.size());
  CHECK(shown.front().color == part_color(PartKind::chassis));
  CHECK(shown.back().color == part_color(PartKind::servo));
}

TEST_CASE(
    "fabrication preview: without assembly.3mf the STLs are laid out side by side on the bed") {
  const auto dir = test::temp_dir("preview_stl_only");
  write_file_atomic(dir / "stl" / "a.stl",
                    stl_binary_bytes({"a", box_mesh({-5, -5, 3}, {5, 5, 8})}));
  write_file_atomic(dir / "stl" / "b.stl",
                    stl_binary_bytes({"b", box_mesh({0, 0, 0}, {20, 4, 2})}));
  const std::vector<NamedMesh> parts = read_fabrication_dir(dir);
  REQUIRE(parts.size() == 2);
  CHECK(parts[0].name == "a");
  const Box3 a = bounding_box(parts[0].mesh), b = bounding_box(parts[1].mesh);
  CHECK(a.min[2] == 0.0);  // dropped onto the bed
  CHECK(b.min[2] == 0.0);
  CHECK(b.min[0] > a.max[0]);  // no overlap along x
}

TEST_CASE(
    "fabrication preview: a folder with neither assembly nor STLs is a user error naming it") {
  const auto dir = test::temp_dir("preview_empty");
  CHECK_THAT(test::error_of([&] { read_fabrication_dir(dir); }),
             Catch::Contains("not a fabricate output directory"));
}
