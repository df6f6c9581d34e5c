// `squama scales import` writes a measured scale atomically, or nothing with exit 2;
// `squama scales` still lists the library.
#include <catch2/catch.hpp>

#include <filesystem>

#include "engine/scale/scale_library.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

namespace {
fs::path data(const std::string& name) {
  return squama::test::data_path("measurements/" + name);
}
}  // namespace

TEST_CASE("scales import cli: writes ID.toml that the library loads, with the measurements path") {
  fs::path lib = squama::test::temp_dir("scales_import_cli") / "scales";
  fs::create_directories(lib);
  auto r = run_squama("scales import " + shell_arg(data("sawtooth_pull.csv")) +
                      " --id saw --out-dir " + shell_arg(lib) + " --footprint-mm 12 8");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  auto s = squama::read_scale_file(lib / "saw.toml");
  CHECK(s.provenance == "measured");
  CHECK(s.measurements == fs::absolute(data("sawtooth_pull.csv")).lexically_normal().string());
  CHECK(s.footprint_length_mm == 12.0);
  CHECK(run_squama("scales --scales " + shell_arg(lib)).output.find("saw") != std::string::npos);
  // Existing file: refused without --force, replaced with it.
  CHECK(run_squama("scales import " + shell_arg(data("sawtooth_pull.csv")) +
                   " --id saw --out-dir " + shell_arg(lib))
            .exit_code == 2);
  CHECK(run_squama("scales import " + shell_arg(data("sawtooth_pull.csv")) +
                   " --id saw --force --out-dir " + shell_arg(lib))
            .exit_code == 0);
}

TEST_CASE("scales import cli: bad rows exit 2 with line numbers and write nothing") {
  fs::path lib = squama::test::temp_dir("scales_import_cli_bad");
  auto r = run_squama("scales import " + shell_arg(data("bad_rows.csv")) +
                      " --id broken --out-dir " + shell_arg(lib));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find(data("bad_rows.csv").string() + ":5: normal_load_n") != std::string::npos);
  CHECK(fs::is_empty(lib));
  CHECK(run_squama("scales import " + shell_arg(data("sawtooth_pull.csv")) +
                   " --id 'a b' --out-dir " + shell_arg(lib))
            .exit_code == 2);
  CHECK(run_squama("scales").exit_code == 0);
}

TEST_CASE(
    "scales import cli: a huge coefficient, thousands of duplicates and a multi-line description") {
  const fs::path dir = squama::test::temp_dir("scales_import_hardening");
  const fs::path lib = dir / "scales";
  fs::create_directories(lib);
  // friction / normal = 1e6 on line 4: located, nothing written, the library still loads.
  squama::write_file_atomic(dir / "huge.csv",
                            "direction_deg,normal_load_n,friction_force_n,trial\n"
                            "0,1,0.2,a\n0,1,0.2,b\n90,1,1e6,a\n90,1,1,b\n180,1,1,a\n180,1,1,b\n"
                            "270,1,1,a\n270,1,1,b\n");
  auto huge = run_squama("scales import " + shell_arg(dir / "huge.csv") + " --id huge --out-dir " +
                         shell_arg(lib));
  CHECK(huge.exit_code == 2);
  CHECK(huge.output.find("huge.csv:4: friction_force_n: friction / normal = 1e+06 is above 10") !=
        std::string::npos);
  CHECK_FALSE(fs::exists(lib / "huge.toml"));
  // 4,000 copies of one (direction, trial): one message per copy at most, capped.
  std::string rows = "direction_deg,normal_load_n,friction_force_n,trial\n";
  for (int i = 0; i < 4000; ++i) rows += "0,1,0.2,a\n";
  squama::write_file_atomic(dir / "dups.csv", rows);
  auto dups = run_squama("scales import " + shell_arg(dir / "dups.csv") + " --id dups --out-dir " +
                         shell_arg(lib));
  CHECK(dups.exit_code == 2);
  CHECK(dups.output.size() < 20000);
  CHECK(dups.output.find("already given on line 2") != std::string::npos);
  CHECK(dups.output.find("more errors") != std::string::npos);
  // A newline in the description still gives valid TOML.
  auto nl =
      run_squama("scales import " + shell_arg(data("sawtooth_pull.csv")) + " --id nl --out-dir " +
                 shell_arg(lib) + " --description \"$(printf 'two\\nlines')\"");
  INFO(nl.output);
  REQUIRE(nl.exit_code == 0);
  CHECK(squama::read_scale_file(lib / "nl.toml").description == "two\nlines");
}
