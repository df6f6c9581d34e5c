#include "engine/io/run_manifest.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;

TEST_CASE(
    "run manifest: run.json carries the command, version, seed, workers, budget and wall time") {
  RunManifest m;
  m.command = "codesign";
  m.method = "trust_region";
  m.project = "projects/three_link_nav.toml";
  m.seed = 18446744073709551615ull;  // the largest seed survives
  m.workers = 2;
  m.control_steps = 122880;
  m.eval_control_steps = 4096;
  m.finished = true;
  m.wall_seconds = 12.5;
  m.extra = {{"designs", 20}};
  const auto dir = test::temp_dir("run_manifest");
  write_run_manifest(dir, m);
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "run.json"));
  CHECK(j["command"] == "codesign");
  CHECK(j["method"] == "trust_region");
  CHECK(j["project"] == "projects/three_link_nav.toml");
  CHECK(j["seed"].get<std::uint64_t>() == 18446744073709551615ull);
  CHECK(j["workers"] == 2);
  CHECK(j["control_steps"] == 122880);
  CHECK(j["eval_control_steps"] == 4096);
  CHECK(j["finished"] == true);
  CHECK(j["wall_seconds"] == 12.5);
  CHECK(j["designs"] == 20);
  CHECK(j["squama_version"] == SQUAMA_VERSION);
}

TEST_CASE("run manifest: evaluation steps are left out when the command does not count them") {
  RunManifest m;
  m.command = "train";
  CHECK_FALSE(run_manifest_json(m).contains("eval_control_steps"));
  CHECK(run_manifest_json(m)["finished"] == false);
}
