#include "engine/parsing/project_writer.h"

#include <catch2/catch.hpp>

#include <filesystem>

#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

// The content of a project, without where it was read from.
Project content(Project p) {
  p.source_file.clear();
  p.line_design = 0;
  for (Link& l : p.links) l.line = 0;
  for (Joint& j : p.joints) j.line = 0;
  p.initial.all.line = 0;
  for (BodyInitial& b : p.initial.bodies) b.line = 0;
  p.world.line = 0;
  for (Obstacle& o : p.world.obstacles) o.line = 0;
  for (WorldObject& o : p.world.objects) o.line = 0;
  p.world.grid.line = 0;
  p.terrain.line = 0;
  return p;
}

Project round_trip(const Project& p) {
  return read_project_text(project_to_toml(p), "saved.toml", test::shipped_scales());
}

}  // namespace

TEST_CASE("project_writer: load, save, load gives the identical project for every shipped project") {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(test::source_dir() / "projects")) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path().string());
    Project original = read_project(entry.path().string(), test::shipped_scales());
    Project again = round_trip(original);
    CHECK(content(again) == content(original));
    CHECK(project_to_toml(again) == project_to_toml(original));  // saving is stable
    ++checked;
  }
  CHECK(checked >= 7);
}

// Angles edited in degrees (as the GUI does) come back bit-exactly; so does everything else.
TEST_CASE("project_writer: edited angles, frozen links, escapes and settings survive bit-exactly") {
  Project p = read_project(test::project_path("three_link_square_rearward.toml").string(), test::shipped_scales());
  p.description = "quote \" backslash \\ newline\n tab\t end";
  p.design.orientation = {deg_to_rad(70.7), wrap_two_pi(deg_to_rad(-0.1)), deg_to_rad(1e-3)};
  p.design.frozen = {false, true, true};
  p.joints[0].rest_angle = deg_to_rad(17.3);
  p.joints[0].lower = deg_to_rad(-57.123);
  p.joints[0].upper = deg_to_rad(99.99);
  p.joints[1].max_speed = deg_to_rad(333.3);
  p.joints[1].kd = 1e-5;
  p.initial.all.heading = deg_to_rad(-33.3);
  p.initial.all.velocity = {0.25, -1e-7};
  p.sim.friction_temperature = 0.003;
  p.optimizer.seed = 123456789;
  p.optimizer.trust_region.candidates = 77;
  p.task.gait[1].phase = deg_to_rad(123.4);
  p.task.gait[1].offset = deg_to_rad(-0.4);
  CHECK(content(round_trip(p)) == content(p));

  p.task = Task{};
  p.task.type = TaskType::point_navigation;
  p.task.target_distance = 0.42;
  p.task.arrival_radius = 0.03;
  CHECK(content(round_trip(p)) == content(p));
}

TEST_CASE("project_writer: write_project creates a file that squama check accepts") {
  fs::path dir = test::temp_dir("project_writer");
  Project p = read_project(test::project_path("fig4_boxes.toml").string(), test::shipped_scales());
  write_project(p, dir / "out" / "boxes.toml");
  Project back = read_project((dir / "out" / "boxes.toml").string(), test::shipped_scales());
  CHECK(content(back) == content(p));
}

// A co-design's radians need not be any double's degrees converted: then the
// saved project carries them as orientation_rad, so a run folder's
// project.toml reproduces the run's design bit for bit.
TEST_CASE("project_writer: a design no degrees can carry exactly is saved with its radians") {
  Project p = read_project(test::project_path("three_link_track.toml").string(), test::shipped_scales());
  p.design.orientation = {0.12727594828920147, 6.084641484559724, 0.6811380089156127};
  const std::string text = project_to_toml(p);
  CHECK(text.find("orientation_rad") != std::string::npos);
  CHECK(round_trip(p).design.orientation == p.design.orientation);
  p.design.orientation = {deg_to_rad(7.5), deg_to_rad(348.0), deg_to_rad(39.0)};
  CHECK(project_to_toml(p).find("orientation_rad") == std::string::npos);  // degrees suffice
  CHECK(round_trip(p).design.orientation == p.design.orientation);
  // Radians that are not the degrees' design are an error naming the field.
  std::string bad = text;
  const size_t at = bad.find("orientation_rad = [");
  REQUIRE(at != std::string::npos);
  bad.replace(at, std::string("orientation_rad = [").size(), "orientation_rad = [1.0, ");
  bad.replace(bad.find("]", at), 0, "");
  const std::string message = test::error_of([&] { read_project_text(bad, "saved.toml", test::shipped_scales()); });
  CHECK_THAT(message, Catch::Contains("design.orientation_rad"));
}
