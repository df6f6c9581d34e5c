// The [world] section: obstacles, a wall grid and self-collision settings
// read with their defaults, survive a save, and bad input names file:line.
#include "engine/parsing/world_reader.h"

#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "engine/contact/collision_world.h"
#include "engine/parsing/project_reader.h"
#include "engine/parsing/project_writer.h"
#include "engine/util/user_error.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

const char* kTwoLinks = R"(
[[link]]
name = "a"
length = 0.1
width = 0.05
mass = 0.12
scale = "iso_0.2"

[[link]]
name = "b"
length = 0.1
width = 0.05
mass = 0.12
scale = "iso_0.2"

[[link]]
name = "c"
length = 0.1
width = 0.05
mass = 0.12
scale = "iso_0.2"

[[joint]]
parent = "a"
child = "b"

[[joint]]
parent = "b"
child = "c"
)";

Project read(const std::string& extra) {
  return read_project_text(std::string(kTwoLinks) + extra, "world.toml", test::shipped_scales());
}

std::string error_of(const std::string& extra) {
  try {
    read(extra);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("world: links touch unless jointed, ignore_pairs and collide_pairs change the pairs") {
  CHECK(build_collision_world(read("")).body_pairs == std::vector<std::array<int, 2>>{{0, 2}});
  CHECK(
      build_collision_world(read("[world]\nignore_pairs = [[\"c\", \"a\"]]\n")).body_pairs.empty());
  CHECK(build_collision_world(read("[world]\ncollide_pairs = [[\"a\", \"b\"]]\n")).body_pairs ==
        std::vector<std::array<int, 2>>{{0, 1}, {0, 2}});
  CHECK(build_collision_world(read("[world]\nself_collision = false\n")).body_pairs.empty());
  // Contact mode has no body contact.
  CHECK_FALSE(read("[simulation]\nmode = \"contact\"\n").world.self_collision);
}

TEST_CASE("world: a wall grid becomes one box per run of '#' in a row, cut into short pieces") {
  Project p = read(R"(
[world.grid]
cell = 0.25
origin = [1.0, 2.0]
rows = ["#####", "#S.E#", "## ##"]
)");
  const std::vector<Obstacle> walls = grid_walls(p.world.grid);
  REQUIRE(walls.size() == 5);  // the top row, two side cells, two bottom runs
  CHECK(walls[0].center.x == Approx(1.0 + 2.5 * 0.25));
  CHECK(walls[0].center.y == Approx(2.0 + 2.5 * 0.25));
  CHECK(walls[0].size.x == Approx(1.25));
  CHECK(walls[0].size.y == Approx(0.25));
  CHECK(walls[3].center.x == Approx(1.0 + 0.25));  // the bottom row's left run "##"
  CHECK(walls[3].center.y == Approx(2.0 + 0.125));
  const CollisionWorld w = build_collision_world(p);
  for (const ConvexShape& s : w.statics)
    CHECK(s.bound <= 0.5 * std::hypot(kObstaclePiece, 0.25) + 1e-12);
  CHECK(w.statics.size() >= 9);  // the 1.25 m top wall alone is 7 pieces
}

TEST_CASE("world: obstacles and the grid survive a save bit-exactly") {
  Project p = read(R"(
[world]
self_collision = true
ignore_pairs = [["a", "c"]]
contact_stiffness = 2.5e5
contact_damping_ratio = 0.3
friction = 0.45

[world.grid]
cell = 0.2
origin = [3.0, -1.0]
rows = ["###", "#.#", "###"]

[[world.obstacle]]
shape = "box"
center = [0.7, 0.1]
size = [0.05, 0.4]
angle_deg = 33

[[world.obstacle]]
shape = "segment"
from = [-1.0, 0.5]
to = [-0.5, 0.9]

[[world.object]]
name = "capsule"
shape = "capsule"
length = 0.07
radius = 0.011
mass = 0.033
friction = 0.27
position = [0.4, -0.6]
heading_deg = 17
velocity = [0.1, 0.2]
angular_velocity_deg = 45

[[world.object]]
name = "tee"
shape = "compound"
mass = 0.2
position = [-0.6, -0.6]
[[world.object.part]]
shape = "box"
size = [0.12, 0.03]
[[world.object.part]]
shape = "box"
center = [0.0, -0.05]
angle_deg = 90
size = [0.08, 0.03]
)");
  REQUIRE(p.world.objects.size() == 2);
  CHECK(p.world.objects[1].parts.size() == 2);
  Project q = read_project_text(project_to_toml(p), "saved.toml", test::shipped_scales());
  auto strip = [](Project x) {
    x.source_file.clear();
    x.world.line = 0;
    x.world.grid.line = 0;
    for (Obstacle& o : x.world.obstacles) o.line = 0;
    for (WorldObject& o : x.world.objects) o.line = 0;
    for (Link& l : x.links) l.line = 0;
    for (Joint& j : x.joints) j.line = 0;
    x.initial.all.line = 0;
    return x;
  };
  CHECK(strip(q).world == strip(p).world);
}

TEST_CASE("world: bad input names the field and line") {
  CHECK_THAT(error_of("[world]\ncontact_stiffness = 5.0\n"),
             Catch::Contains("world.toml:") &&
                 Catch::Contains("world.contact_stiffness: must be within 1e2 .. 1e9"));
  CHECK_THAT(error_of("[world]\nignore_pairs = [[\"a\"]]\n"),
             Catch::Contains("world.ignore_pairs: expected a pair"));
  CHECK_THAT(error_of("[world]\nignore_pairs = [[\"a\", \"a\"]]\n"),
             Catch::Contains("got 'a' twice"));
  CHECK_THAT(error_of("[world.grid]\ncell = 0.2\nrows = [\"###\", \"##\"]\n"),
             Catch::Contains("world.grid.rows: row 1 has 2 cells but row 0 has 3"));
  CHECK_THAT(error_of("[world.grid]\ncell = 0.2\nrows = [\"#x#\"]\n"),
             Catch::Contains("row 0 column 1: 'x' is not a cell"));
  CHECK_THAT(error_of("[world.grid]\ncell = 0.2\nrows = [\"SS\"]\n"),
             Catch::Contains("has 2 'S' and 0 'E'"));
  // A wall grid under the robot at the start.
  CHECK_THAT(
      error_of("[world.grid]\ncell = 0.2\norigin = [-0.3, -0.1]\nrows = [\"#..\"]\n"),
      Catch::Contains("world.toml:") && Catch::Contains("world.grid: a wall overlaps link 'b'"));
  CHECK_THAT(error_of("[world]\nsegment = 1\n"), Catch::Contains("world.segment"));
}
