#include "engine/io/json_file.h"

#include <catch2/catch.hpp>

#include "test_paths.h"

using namespace squama;

TEST_CASE(
    "json file: a syntax error is reported at the file's line, without the library's prefix") {
  const std::string msg =
      test::error_of([] { parse_json_text("policy.json", "{\n  \"a\": 1,\n  \"b\": ]\n}\n"); });
  CHECK_THAT(msg, Catch::StartsWith("policy.json:3: not valid JSON (column "));
  CHECK_THAT(msg, !Catch::Contains("json.exception"));
  CHECK_THAT(msg, !Catch::Contains("parse error at line"));
}

TEST_CASE("json file: a number beyond double range is named as not finite") {
  const std::string msg = test::error_of([] { parse_json_text("d.json", "{\"x\": 1e999}"); });
  CHECK_THAT(msg, Catch::StartsWith("d.json: a number is not finite in double precision"));
  CHECK_THAT(msg, !Catch::Contains("json.exception"));
}

TEST_CASE("json file: valid text parses to the same value") {
  const nlohmann::json j = parse_json_text("ok.json", "{\"w\": [1, 2.5], \"s\": \"x\"}");
  CHECK(j["w"][1] == 2.5);
  CHECK(j["s"] == "x");
  CHECK_THAT(test::error_of([] { parse_json_text("empty.json", ""); }),
             Catch::StartsWith("empty.json:1: not valid JSON"));
}
