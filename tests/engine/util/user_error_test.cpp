#include "engine/util/user_error.h"

#include <catch2/catch.hpp>

#include "test_paths.h"

using namespace squama;

TEST_CASE("user error: file:line: field: message, with the line left out when unknown") {
  CHECK(located("p.toml", 12, "link 'head': mass", "must be > 0") ==
        "p.toml:12: link 'head': mass: must be > 0");
  CHECK(located("p.toml", 0, "design", "missing") == "p.toml: design: missing");
  CHECK(located("p.toml", 3, "", "not valid TOML") == "p.toml:3: not valid TOML");
  CHECK(located("d.json", 0, "", "empty") == "d.json: empty");
}

TEST_CASE("user error: throw_user_error throws the located message") {
  CHECK(test::error_of([] { throw_user_error("s.csv", 4, "mu_0", "is NaN"); }) ==
        "s.csv:4: mu_0: is NaN");
}
