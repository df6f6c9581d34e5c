// io/toml_table: the checked view every project reader goes through. Each
// error names file:line, the field path and what is allowed; unknown keys get
// a did-you-mean; numbers are finite and integers count as numbers.
#include <catch2/catch.hpp>

#include "engine/io/toml_table.h"
#include "engine/util/user_error.h"
#include "test_paths.h"

using namespace squama;
using test::error_of;

namespace {

const char* kText = R"(name = "snake"
mass = 2
width = 0.5
wave = "square"

[[link]]
length = 0.1

[[link]]
length = -0.2
colour = "red"
)";

}  // namespace

TEST_CASE(
    "toml table: a wrong type, a missing key and a bad value name file:line, the field and what is "
    "allowed") {
  const toml::table doc = parse_toml_text(kText, "robot.toml");
  TomlTable t(doc, "robot.toml", "");
  CHECK(error_of([&] { t.number("name"); }) ==
        "robot.toml:1: name: expected a number, got a string");
  CHECK(error_of([&] { t.string("mass"); }) ==
        "robot.toml:2: mass: expected a string, got an integer");
  CHECK(error_of([&] { t.number("height"); }).find("height") != std::string::npos);
  CHECK(error_of([&] {
          t.choice_or("wave", {"sine", "triangle"}, "sine");
        }).rfind("robot.toml:4: wave: unknown value 'square'", 0) == 0);
  CHECK(error_of([&] {
          t.choice_or("wave", {"sine", "triangle"}, "sine");
        }).find("allowed: 'sine' or 'triangle'") != std::string::npos);
  CHECK(error_of([&] { t.numbers_fixed("mass", 2); }) ==
        "robot.toml:2: mass: expected an array of numbers, got an integer");
}

TEST_CASE(
    "toml table: integers are numbers, bounds hold, and fallbacks apply only when the key is "
    "absent") {
  const toml::table doc = parse_toml_text(kText, "robot.toml");
  TomlTable t(doc, "robot.toml", "");
  CHECK(t.number("mass") == 2.0);
  CHECK(t.positive("width") == 0.5);
  CHECK(t.number_or("height", 0.02) == 0.02);
  CHECK(t.number_or("width", 7.0) == 0.5);
  CHECK_FALSE(t.number_opt("depth").has_value());
  CHECK(t.integer("mass") == 2);
  CHECK(error_of([&] { t.integer("width"); }) ==
        "robot.toml:3: width: expected an integer, got a number");
  const toml::table links = parse_toml_text("a = -1.5\nb = inf\n", "x.toml");
  TomlTable l(links, "x.toml", "sim");
  CHECK(error_of([&] { l.positive("a"); }) == "x.toml:1: sim.a: must be > 0 (got -1.5)");
  CHECK(error_of([&] { l.non_negative_or("a", 0); }) == "x.toml:1: sim.a: must be >= 0 (got -1.5)");
  CHECK(error_of([&] { l.number("b"); }) == "x.toml:2: sim.b: must be a finite number (got inf)");
}

TEST_CASE(
    "toml table: table arrays carry their index into the field path and the line of each entry") {
  const toml::table doc = parse_toml_text(kText, "robot.toml");
  TomlTable t(doc, "robot.toml", "");
  std::vector<TomlTable> links = t.table_array("link");
  REQUIRE(links.size() == 2);
  CHECK(links[0].positive("length") == 0.1);
  CHECK(links[1].path() == "link[2]");
  CHECK(error_of([&] { links[1].positive("length"); }) ==
        "robot.toml:10: link[2].length: must be > 0 (got -0.2)");
  CHECK(t.table_array("joint").empty());
}

TEST_CASE("toml table: finish() rejects a key nobody read, with the nearest known key") {
  const toml::table doc = parse_toml_text(kText, "robot.toml");
  TomlTable t(doc, "robot.toml", "");
  std::vector<TomlTable> links = t.table_array("link");
  links[1].number("length");
  const std::string e = error_of([&] { links[1].finish({"color"}); });
  INFO(e);
  CHECK(e.rfind("robot.toml:11: link[2].colour: unknown key", 0) == 0);
  CHECK(e.find("color") != std::string::npos);  // did you mean
  links[1].allow("colour");
  CHECK_NOTHROW(links[1].finish());
}

TEST_CASE(
    "toml table: a syntax error and a missing file are user errors with the file (and line)") {
  CHECK(error_of([] {
          parse_toml_text("a = 1\nb = = 2\n", "bad.toml");
        }).rfind("bad.toml:2: TOML syntax error", 0) == 0);
  CHECK(error_of([] {
          parse_toml_file("/nonexistent/robot.toml");
        }).find("/nonexistent/robot.toml") != std::string::npos);
}
