// io/json_reader: the one checked reader of every JSON input. Each failure
// says file, JSON path, what was expected and what was found; nothing of the
// JSON library's own text reaches the user; only regular files are read.
#include <catch2/catch.hpp>

#include <fstream>

#include "engine/io/json_file.h"
#include "engine/io/json_reader.h"
#include "engine/util/user_error.h"
#include "test_paths.h"

using namespace squama;
using test::error_of;

namespace {

const nlohmann::json kDoc = nlohmann::json::parse(R"({
  "records": [{"score": 1.5, "orientation_deg": [0, 90]}, {"score": "high", "orientation_deg": [1]}],
  "count": 3, "steps": -1, "name": "run", "flag": true, "gap": null
})");

}  // namespace

TEST_CASE(
    "json reader: values are read along their paths and checked for type, range and finiteness") {
  const JsonReader r("ckpt.json", kDoc);
  CHECK(r["records"].size() == 2);
  CHECK(r["records"][0]["score"].number() == 1.5);
  CHECK(r["records"][0]["orientation_deg"].numbers(2, 0, 360) == std::vector<double>{0, 90});
  CHECK(r["count"].integer(0, 10) == 3);
  CHECK(r["name"].string() == "run");
  CHECK(r["flag"].boolean());
  CHECK(std::isnan(r["gap"].number_or_null()));
  CHECK(r.has("count"));
  CHECK_FALSE(r.has("missing"));
  CHECK(r["records"][1]["score"].path() == "records[1].score");
}

TEST_CASE(
    "json reader: every failure names the file, the JSON path, what was expected and what was "
    "found") {
  const JsonReader r("ckpt.json", kDoc);
  CHECK(error_of([&] { r["records"][1]["score"].number(); }) ==
        "ckpt.json: records[1].score: expected a finite number, found \"high\"");
  CHECK(error_of([&] { r["records"][1]["score"].number_or_null(); }) ==
        "ckpt.json: records[1].score: expected a number or null, found \"high\"");
  CHECK(error_of([&] { r["records"][2]; }) ==
        "ckpt.json: records: expected an array of at least 3, found an array of 2");
  CHECK(error_of([&] { r["records"][0]["orientation_deg"].numbers(3); }) ==
        "ckpt.json: records[0].orientation_deg: expected an array of 3, found an array of 2");
  CHECK(error_of([&] { r["records"][0]["orientation_deg"].numbers(2, 0, 45); }) ==
        "ckpt.json: records[0].orientation_deg[1]: expected a number within [0, 45], found 90");
  CHECK(error_of([&] { r["steps"].non_negative(); }) ==
        "ckpt.json: steps: expected a finite number >= 0, found -1");
  CHECK(error_of([&] { r["count"].integer(5, 10); }) ==
        "ckpt.json: count: expected an integer within [5, 10], found 3");
  CHECK(error_of([&] { r["payload"]; }) == "ckpt.json: payload: missing");
  CHECK(error_of([&] { r["name"]["x"]; }) ==
        "ckpt.json: name: expected an object with \"x\", found \"run\"");
  CHECK(error_of([&] { r["flag"].string(); }) == "ckpt.json: flag: expected a string, found true");
}

TEST_CASE(
    "json reader: files are parsed without the library's text, and only regular files are read") {
  const auto dir = test::temp_dir("json_reader");
  std::ofstream(dir / "bad.json") << "{\"a\": [1, 2,\n ]}";
  const std::string syntax = error_of([&] { read_json_file((dir / "bad.json").string()); });
  INFO(syntax);
  CHECK(syntax.rfind((dir / "bad.json").string(), 0) == 0);
  CHECK(syntax.find("json.exception") == std::string::npos);
  // A number beyond double's range is a located error, not a library overflow.
  const std::string huge = error_of([] { parse_json_text("d.json", "{\"x\": 1e400}"); });
  CHECK(huge.rfind("d.json", 0) == 0);
  CHECK(huge.find("json.exception") == std::string::npos);
  CHECK(error_of([&] { read_json_file((dir / "none.json").string()); }).find("none.json") !=
        std::string::npos);
  CHECK(error_of([] { read_json_file("/dev/zero"); }).find("/dev/zero") != std::string::npos);
  CHECK(error_of([&] { read_json_file(dir.string()); }).find(dir.string()) != std::string::npos);
}
