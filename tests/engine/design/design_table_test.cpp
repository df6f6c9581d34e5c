#include "engine/design/design_table.h"

#include <catch2/catch.hpp>

#include <limits>

#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("design table: one degree column per link, in link order") {
  const Project p = test::shipped_project("three_link_spin.toml");
  CHECK(link_degree_header(p) ==
        "," + p.links[0].name + "_deg," + p.links[1].name + "_deg," + p.links[2].name + "_deg");
}

TEST_CASE("design table: cells carry 10 significant digits, a non-finite value is an empty cell") {
  CHECK(csv_number(0.1234567890123) == "0.123456789");
  CHECK(csv_number(-2.5) == "-2.5");
  CHECK(csv_number(std::numeric_limits<double>::quiet_NaN()) == "");
  CHECK(csv_number(std::numeric_limits<double>::infinity()) == "");
  CHECK(degree_cells({0.0, kPi / 2, deg_to_rad(307.25)}) == ",0,90,307.25");
  CHECK(degree_cells({}) == "");
}

TEST_CASE("design table: progress lines list the angles in degrees with the given decimals") {
  CHECK(degrees_text({deg_to_rad(307.4), deg_to_rad(313.6), deg_to_rad(134)}) == "307, 314, 134");
  CHECK(degrees_text({deg_to_rad(12.345)}, 2) == "12.35");
  CHECK(degrees_text({}) == "");
}
