#include "fabrication/fabrication_preview.h"

#include <catch2/catch.hpp>

#include <map>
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

TEST_CASE(
    "fabrication preview: one link's parts are its stack, its scales, its servos and the adapter "
    "driving it, exploded, each level rises by the gap") {
  const ScaleLibrary scales = ScaleLibrary::load(test::source_dir() / "scales");
  const Project p = read_project(test::project_path("three_link_spin.toml").string(), scales);
  const std::vector<NamedMesh> all = generate_assembly(p, scales);
  const std::vector<NamedMesh> mid = parts_of_link(p, "mid", all);
  std::set<std::string> names;
  for (const NamedMesh& m : mid) names.insert(m.name);
  // 'mid' hangs from 'neck' (head -> mid) and seats the servo of 'waist' (mid -> tail).
  for (const char* n : {"mid_chassis", "mid_bottom_panel", "mid_body", "mid_upper_panel",
                        "mid_top_cover", "mid_servo_cap", "mid_scale_1", "servo_waist", "neck_horn_adapter"})
    CHECK(names.count(n));
  for (const NamedMesh& m : mid) {
    CHECK(m.name.rfind("head_", 0) != 0);
    CHECK(m.name.rfind("tail_", 0) != 0);
    CHECK(m.name != "servo_neck");
    CHECK(m.name != "waist_horn_adapter");
  }
  CHECK_THAT(test::error_of([&] { parts_of_link(p, "nope", all); }),
             Catch::Contains("no link named 'nope'"));

  const std::vector<NamedMesh> ex = exploded(mid, 10.0);
  REQUIRE(ex.size() == mid.size());
  for (size_t i = 0; i < ex.size(); ++i) {
    const double lift = bounding_box(ex[i].mesh).min[2] - bounding_box(mid[i].mesh).min[2];
    if (mid[i].name == "mid_chassis") CHECK(lift == Approx(0.0).margin(1e-9));
    if (mid[i].name == "mid_body") CHECK(lift == Approx(20.0));
    if (mid[i].name == "mid_servo_cap") CHECK(lift == Approx(50.0));
    if (mid[i].name == "neck_horn_adapter") CHECK(lift == Approx(70.0));
    if (mid[i].name == "mid_scale_1") CHECK(lift == Approx(-10.0));
  }
}

TEST_CASE(
    "fabrication preview: exploded, a servo that hangs in a leg's cradle sits between the retainer "
    "and the leg") {
  const TriMesh unit = box_mesh({0, 0, 0}, {1, 1, 1});
  const std::vector<NamedMesh> parts = {{"hip_leg", unit},
                                        {"hip_retainer", unit},
                                        {"servo_hip", unit},
                                        {"servo_waist", unit},
                                        {"body_body", unit}};
  const std::vector<NamedMesh> ex = exploded(parts, 10.0);
  std::map<std::string, double> lift;
  for (const NamedMesh& m : ex) lift[m.name] = bounding_box(m.mesh).min[2];
  CHECK(lift["hip_retainer"] == Approx(-20.0));
  CHECK(lift["servo_hip"] == Approx(-10.0));  // below its cradle, above the retainer
  CHECK(lift["hip_leg"] == Approx(0.0).margin(1e-9));
  CHECK(lift["servo_waist"] == Approx(20.0));  // a link stack's servo rides with the body
  CHECK(lift["body_body"] == Approx(20.0));
}
