// Inputs that used to crash squama, hang it, or damage files: each is now a
// located user error (exit 2) and leaves the system as it was.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "engine/util/atomic_file.h"
#include "test_paths.h"

using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

TEST_CASE("hardening: a malformed policy is a located error in eval, never a crash") {
  const fs::path dir = squama::test::temp_dir("hardening_policy");
  const std::string nav = shell_arg(squama::test::data_path("projects/tiny_nav.toml"));
  REQUIRE(run_squama("train " + nav + " --steps 2048 --workers 1 --out " + shell_arg(dir / "run"))
              .exit_code == 0);
  const nlohmann::json good = nlohmann::json::parse(squama::read_file(dir / "run" / "policy.json"));
  struct Case {
    const char* what;
    std::function<void(nlohmann::json&)> tamper;
    const char* message;
  };
  for (const Case& c :
       {Case{"an empty weight row",
             [](nlohmann::json& j) { j["layers"][0]["weights"][3] = nlohmann::json::array(); },
             "layers[0].weights[3]: expected an array of 12"},
        Case{"a row one value short",
             [](nlohmann::json& j) { j["layers"][1]["weights"][1].erase(0); },
             "layers[1].weights[1]: expected an array of 64"},
        Case{"a short bias", [](nlohmann::json& j) { j["layers"][2]["bias"].erase(0); },
             "layers[2].bias"},
        Case{"a negative variance", [](nlohmann::json& j) { j["observation"]["var"][7] = -1.0; },
             "observation.var[7]: expected a finite number >= 0"},
        Case{"a zero clip", [](nlohmann::json& j) { j["observation"]["clip"] = 0.0; },
             "observation.clip"}}) {
    INFO(c.what);
    nlohmann::json j = good;
    c.tamper(j);
    squama::write_file_atomic(dir / "bad.json", j.dump());
    auto r = run_squama("eval " + nav + " --policy " + shell_arg(dir / "bad.json") +
                        " --episodes 1 --out " + shell_arg(dir / "ev"));
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("bad.json") != std::string::npos);
    CHECK(r.output.find(c.message) != std::string::npos);
  }
}

TEST_CASE("hardening: outputs refuse empty paths and never replace a device") {
  const std::string project =
      shell_arg(squama::test::project_path("three_link_square_rearward.toml"));
  auto empty = run_squama("simulate " + project + " --seconds 0.1 --out ''");
  CHECK(empty.exit_code == 2);
  CHECK(empty.output.find("--out: must not be empty") != std::string::npos);
  auto device = run_squama("render " + project + " --view topology --out /dev/null");
  CHECK(device.exit_code == 2);
  CHECK(device.output.find("/dev/null: exists and is not a regular file") != std::string::npos);
  struct stat st {};
  REQUIRE(::stat("/dev/null", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));  // still the device
  // DIR/ is DIR.
  const fs::path dir = squama::test::temp_dir("hardening_slash");
  CHECK(run_squama("simulate " + project + " --seconds 0.1 --out " + shell_arg(dir.string() + "/"))
            .exit_code == 0);
  CHECK(fs::exists(dir / "summary.json"));
}

TEST_CASE("hardening: a design file that is a device is refused at once, not read forever") {
  const std::string project =
      shell_arg(squama::test::project_path("three_link_square_rearward.toml"));
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_squama("simulate " + project + " --design /dev/zero --out " +
                      shell_arg(squama::test::temp_dir("hardening_zero")));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("/dev/zero: is not a regular file") != std::string::npos);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 10.0);
}

TEST_CASE("hardening: every command refuses an empty --out, and fabricate takes DIR/ as DIR") {
  const std::string project =
      shell_arg(squama::test::project_path("three_link_square_rearward.toml"));
  for (const std::string& args :
       {"deploy " + project + " --out ''", "fabricate " + project + " --out ''",
        "eval " + project + " --out ''",
        "scales import " + shell_arg(squama::test::data_path("measurements/sawtooth_pull.csv")) +
            " --id x --out-dir ''"}) {
    INFO(args);
    auto r = run_squama(args);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("must not be empty") != std::string::npos);
  }
  const fs::path dir = squama::test::temp_dir("hardening_fab") / "newdir";
  auto fab = run_squama("fabricate " + shell_arg(squama::test::project_path("five_link_fab.toml")) +
                        " --out " + shell_arg(dir.string() + "/"));
  INFO(fab.output);
  CHECK(fab.exit_code == 0);
  CHECK(fs::exists(dir / "bom.json"));
}
