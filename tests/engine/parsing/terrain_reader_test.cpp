// parsing/terrain_reader: a project's [terrain] table, read with file:line
// errors.
#include "engine/parsing/terrain_reader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "test_paths.h"

using namespace squama;

namespace {

const ScaleLibrary& scales() {
  static const ScaleLibrary s = ScaleLibrary::load(test::source_dir() / "scales");
  return s;
}

// ski.toml with its [terrain] table replaced by `terrain` (at line 74).
std::string ski_with(const std::string& terrain) {
  std::ifstream in(test::project_path("ski.toml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const size_t at = s.find("\n[terrain]\n") + 1;  // the table, not the comment naming it
  const size_t end = s.find("\n[", at + 1);
  return s.substr(0, at) + terrain + (end == std::string::npos ? "" : s.substr(end));
}

}  // namespace

TEST_CASE("terrain reader: the ski slope's angle, relief and seed") {
  const Project p = read_project(test::project_path("ski.toml").string(), scales());
  CHECK(p.terrain.slope == Approx(deg_to_rad(20.0)));
  CHECK(p.terrain.downhill == 0.0);
  CHECK(p.terrain.relief == Relief::noise);
  CHECK(p.terrain.amplitude == 0.01);
  CHECK(p.terrain.wavelength == 0.6);
  CHECK(p.terrain.seed == 7);
  CHECK(p.terrain.line == 74);
}

TEST_CASE(
    "terrain reader: a grid of the wrong size, a slope of 90 deg or a terrain in planar mode is an "
    "error at its line") {
  CHECK_THROWS_WITH(read_project_text(ski_with("[terrain]\nrelief = \"grid\"\nrows = 2\ncols = "
                                               "3\ncell = 0.1\nheights = [0, 0, 0, 0, 0]\n"),
                                      "ski.toml", scales()),
                    Catch::Contains("ski.toml:79") && Catch::Contains("terrain.heights") &&
                        Catch::Contains("needs 6"));
  CHECK_THROWS_WITH(
      read_project_text(ski_with("[terrain]\nslope_deg = 90\n"), "ski.toml", scales()),
      Catch::Contains("ski.toml:75") && Catch::Contains("terrain.slope_deg"));
  std::string planar = ski_with("[terrain]\nslope_deg = 5\n");
  planar.replace(planar.find("mode = \"contact\""), 16, "mode = \"planar\"");
  CHECK_THROWS_WITH(read_project_text(planar, "ski.toml", scales()),
                    Catch::Contains("simulation.mode = \"contact\""));
}
