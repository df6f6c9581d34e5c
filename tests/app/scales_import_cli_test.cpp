// `squama scales import` writes a measured scale atomically, or nothing with exit 2;
// `squama scales` still lists the library.
#include <catch2/catch.hpp>

#include <filesystem>

#include "engine/scale/scale_library.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using squama::test::run_squama;
namespace fs = std::filesystem;

namespace {
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
fs::path data(const std::string& name) { return squama::test::data_path("measurements/" + name); }
}  // namespace

TEST_CASE("scales import cli: writes ID.toml that the library loads, with the measurements path") {
  fs::path lib = squama::test::temp_dir("scales_import_cli") / "scales";
  fs::create_directories(lib);
  auto r = run_squama("scales import " + q(data("sawtooth_pull.csv")) + " --id saw --out-dir " + q(lib) +
                      " --footprint-mm 12 8");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  auto s = squama::read_scale_file(lib / "saw.toml");
  CHECK(s.provenance == "measured");
  CHECK(s.measurements == fs::absolute(data("sawtooth_pull.csv")).lexically_normal().string());
  CHECK(s.footprint_length_mm == 12.0);
  CHECK(run_squama("scales --scales " + q(lib)).output.find("saw") != std::string::npos);
  // Existing file: refused without --force, replaced with it.
  CHECK(run_squama("scales import " + q(data("sawtooth_pull.csv")) + " --id saw --out-dir " + q(lib)).exit_code == 2);
  CHECK(run_squama("scales import " + q(data("sawtooth_pull.csv")) + " --id saw --force --out-dir " + q(lib)).exit_code == 0);
}

TEST_CASE("scales import cli: bad rows exit 2 with line numbers and write nothing") {
  fs::path lib = squama::test::temp_dir("scales_import_cli_bad");
  auto r = run_squama("scales import " + q(data("bad_rows.csv")) + " --id broken --out-dir " + q(lib));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find(data("bad_rows.csv").string() + ":5: normal_load_n") != std::string::npos);
  CHECK(fs::is_empty(lib));
  CHECK(run_squama("scales import " + q(data("sawtooth_pull.csv")) + " --id 'a b' --out-dir " + q(lib)).exit_code == 2);
  CHECK(run_squama("scales").exit_code == 0);
}
