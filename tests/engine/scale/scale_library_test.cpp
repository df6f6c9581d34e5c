#include "engine/scale/scale_library.h"

#include <catch2/catch.hpp>

#include <fstream>

#include "engine/util/user_error.h"
#include "test_paths.h"

using namespace squama;

TEST_CASE("scale library: ships the paper's scale types with coefficients 0.2 and 1.0") {
  ScaleLibrary lib = ScaleLibrary::load(test::source_dir() / "scales");
  for (const char* id : {"iso_0.2", "iso_0.8", "iso_1.0", "directional", "left_right", "rearward"})
    CHECK(lib.find(id) != nullptr);
  for (const auto& id : lib.ids()) {
    if (id == "iso_0.8") continue;
    for (double m : lib.at(id).mu) CHECK((m == 0.2 || m == 1.0));
  }
  const ScaleType& d = lib.at("directional");
  CHECK(d.mu[0] == 0.2);
  CHECK(d.mu[4] == 1.0);
  CHECK(d.provenance == "nominal");
  const ScaleType& lr = lib.at("left_right");
  CHECK(lr.mu[2] == 0.2);  // sliding to the left (+y) is easy
  CHECK(lr.mu[6] == 1.0);  // to the right it grips
}

TEST_CASE("scale library: an unknown id suggests the closest one") {
  ScaleLibrary lib = ScaleLibrary::load(test::source_dir() / "scales");
  try {
    lib.at("rearwrd");
    FAIL("expected an error");
  } catch (const UserError& e) {
    CHECK(std::string(e.what()).find("did you mean 'rearward'?") != std::string::npos);
  }
}

TEST_CASE("scale library: a bad scale file names the file, line and field") {
  auto dir = test::temp_dir("bad_scale");
  std::ofstream(dir / "bad.toml") << "id = \"bad\"\nmu = [0.2, 0.2, 0.2, 0.2, -1, 0.2, 0.2, 0.2]\n"
                                     "footprint_mm = [10, 10]\n";
  try {
    ScaleLibrary::load(dir);
    FAIL("expected an error");
  } catch (const UserError& e) {
    std::string what = e.what();
    CHECK(what.find((dir / "bad.toml").string() + ":2: mu: coefficient 5 (at 180 deg) must be > 0") == 0);
  }
  std::ofstream(dir / "bad.toml") << "id = \"bad\"\nmu = [0.2, 0.2]\nfootprint_mm = [10, 10]\n";
  CHECK_THROWS_WITH(ScaleLibrary::load(dir), Catch::Contains("mu: expected 8 numbers, got 2"));
}
