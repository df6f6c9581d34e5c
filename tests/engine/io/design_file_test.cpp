// Design files give one orientation per link; every mistake names the file and field.
#include "engine/io/design_file.h"

#include <catch2/catch.hpp>

#include "engine/parsing/project_reader.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;

namespace {
Project rearward() {
  static ScaleLibrary lib = ScaleLibrary::load(test::source_dir() / "scales");
  return read_project(test::project_path("three_link_square_rearward.toml").string(), lib);
}
std::string write(const std::string& name, const std::string& text) {
  auto path = test::temp_dir("design_file") / name;
  write_file_atomic(path, text);
  return path.string();
}
}  // namespace

TEST_CASE(
    "design file: orientations are read in degrees, wrapped to 0..360 deg, extra keys ignored") {
  auto d = read_design_file(
      write("ok.json", R"({"orientation_deg": [90, -90, 450], "objective": 1.5})"), rearward());
  REQUIRE(d.size() == 3);
  CHECK(d[0] == Approx(deg_to_rad(90)).margin(1e-12));
  CHECK(d[1] == Approx(deg_to_rad(270)).margin(1e-12));
  CHECK(d[2] == Approx(deg_to_rad(90)).margin(1e-12));
}

TEST_CASE("design file: missing file, bad JSON, wrong count and non-numbers are user errors") {
  Project p = rearward();
  CHECK_THROWS_WITH(read_design_file("/nonexistent/d.json", p),
                    Catch::Contains("/nonexistent/d.json: no such file"));
  std::string bad = write("bad.json", "{\n  \"orientation_deg\": [1, 2,\n}");
  CHECK_THROWS_WITH(read_design_file(bad, p), Catch::StartsWith(bad + ":3: not valid JSON"));
  // The library's own "[json.exception.parse_error.101] parse error at line 3" stays out (fuzz
  // finding).
  CHECK_THROWS_WITH(read_design_file(bad, p),
                    !Catch::Contains("json.exception") && !Catch::Contains("parse error at"));
  std::string overflow = write("overflow.json", R"({"orientation_deg": [1, 2, 1e999]})");
  CHECK_THROWS_WITH(
      read_design_file(overflow, p),
      Catch::Contains("overflow.json: a number is not finite in double precision ('1e999')"));
  std::string count = write("count.json", R"({"orientation_deg": [1, 2]})");
  CHECK_THROWS_WITH(read_design_file(count, p),
                    Catch::Contains("orientation_deg: expected an array of 3 numbers (degrees), "
                                    "one per link of project 'three_link_square_rearward'"));
  std::string text = write("text.json", R"({"orientation_deg": [1, "x", 3]})");
  CHECK_THROWS_WITH(
      read_design_file(text, p),
      Catch::Contains(
          "orientation_deg[1]: expected a number within [-1000000, 1000000], found \"x\""));
  std::string huge = write("huge.json", R"({"orientation_deg": [1, 1e999, 3]})");
  CHECK_THROWS_WITH(read_design_file(huge, p), Catch::Contains(huge + ": a number is not finite"));
  std::string none = write("none.json", R"({"orientations": []})");
  CHECK_THROWS_WITH(read_design_file(none, p), Catch::Contains("orientation_deg: missing"));
}
