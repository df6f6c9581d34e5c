// The executable's contract: help, version, exit codes (0 ok, 2 user error).
#include <catch2/catch.hpp>

#include "test_paths.h"

using squama::test::run_squama;

TEST_CASE("cli: help and version succeed") {
  auto help = run_squama("--help");
  CHECK(help.exit_code == 0);
  CHECK(help.output.find("check") != std::string::npos);
  auto version = run_squama("--version");
  CHECK(version.exit_code == 0);
  CHECK(version.output.find("squama ") != std::string::npos);
  CHECK(run_squama("check --help").exit_code == 0);
}

TEST_CASE("cli: bad arguments exit with code 2") {
  CHECK(run_squama("").exit_code == 2);
  CHECK(run_squama("no-such-command").exit_code == 2);
  CHECK(run_squama("check --no-such-flag x.toml").exit_code == 2);
}

TEST_CASE("cli: check passes on a shipped project and prints its summary") {
  auto r = run_squama("check '" +
                      squama::test::project_path("three_link_square_rearward.toml").string() + "'");
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("3 links, 2 joints, 1 bodies, 5 DOFs") != std::string::npos);
  CHECK(r.output.find("total length 0.300 m") != std::string::npos);
  CHECK(r.output.find("rearward") != std::string::npos);
  CHECK(r.output.find("engine   planar_kernel (automatic") != std::string::npos);
  // Contact mode runs on Simbody; an explicit --engine simbody overrides the default.
  auto c = run_squama("check '" + squama::test::project_path("three_link_square_contact.toml").string() + "'");
  CHECK(c.output.find("engine   simbody (automatic") != std::string::npos);
  auto s = run_squama("simulate '" + squama::test::project_path("three_link_square_rearward.toml").string() +
                      "' --seconds 1 --engine simbody --out " +
                      squama::test::shell_arg(squama::test::temp_dir("cli_engine")));
  INFO(s.output);
  CHECK(s.exit_code == 0);
  CHECK(s.output.find("on simbody") != std::string::npos);
  auto bad = run_squama("simulate '" + squama::test::project_path("three_link_square_contact.toml").string() +
                        "' --seconds 1 --engine planar_kernel --out " +
                        squama::test::shell_arg(squama::test::temp_dir("cli_engine_bad")));
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("three_link_square_contact.toml runs contact mode") != std::string::npos);
}

TEST_CASE("cli: check on a broken or missing file exits 2 with the location") {
  auto bad = squama::test::data_path("broken/unknown_key.toml").string();
  auto r = run_squama("check '" + bad + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("error: " + bad + ":") != std::string::npos);
  CHECK(r.output.find("did you mean 'length'?") != std::string::npos);
  auto missing = run_squama("check /nonexistent/robot.toml");
  CHECK(missing.exit_code == 2);
  CHECK(missing.output.find("/nonexistent/robot.toml: no such file") != std::string::npos);
}

TEST_CASE("cli: scales lists raw and effective profiles, and JSON for programs") {
  auto r = run_squama("scales");
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("directional") != std::string::npos);
  CHECK(r.output.find("effective") != std::string::npos);
  auto j = run_squama("scales --json");
  CHECK(j.exit_code == 0);
  CHECK(j.output.find("\"mu_effective\"") != std::string::npos);
}
