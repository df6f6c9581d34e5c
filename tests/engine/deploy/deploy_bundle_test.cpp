#include "engine/deploy/deploy_bundle.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "engine/parsing/project_reader.h"
#include "engine/util/atomic_file.h"
#include "engine/util/check.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

Project snake() {
  static const ScaleLibrary lib = ScaleLibrary::load(test::source_dir() / "scales");
  return read_project(test::data_path("deploy/calibrated_snake.toml").string(), lib);
}

std::vector<std::string> names(const DeployBundle& b) {
  std::vector<std::string> n;
  for (const auto& f : b.files) n.push_back(f.first);
  return n;
}

// Entries of `dir`'s parent other than `dir` itself: staging or backup leftovers.
std::vector<std::string> siblings(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    if (e.path().filename() != dir.filename()) out.push_back(e.path().filename().string());
  return out;
}

}  // namespace

TEST_CASE(
    "deploy bundle: open loop is schedule, manifest and runner, a policy replaces the schedule") {
  const DeployBundle open = make_deploy_bundle(snake(), {});
  CHECK(names(open) == std::vector<std::string>{"schedule.csv", "manifest.json", "run.py"});
  CHECK(nlohmann::json::parse(open.file("manifest.json"))["mode"] == "open_loop");
  CHECK_THROWS_AS(open.file("policy.json"), InternalError);

  DeployOptions o;
  o.policy_file = test::data_path("deploy/policy_tiny.json").string();
  const DeployBundle closed = make_deploy_bundle(snake(), o);
  CHECK(names(closed) == std::vector<std::string>{"policy.json", "manifest.json", "run.py"});
  CHECK(closed.file("policy.json") == read_file(o.policy_file));
  CHECK(nlohmann::json::parse(closed.file("manifest.json"))["mode"] == "closed_loop");
}

TEST_CASE("deploy bundle: a design file sets the manifest's orientations and source") {
  const Project p = snake();
  const auto dir = test::temp_dir("deploy_bundle_design");
  const fs::path design = dir / "design.json";
  write_file_atomic(design, "{\"orientation_deg\": [0, 90, 180, 270]}\n");
  DeployOptions o;
  o.design_file = design.string();
  const nlohmann::json m = nlohmann::json::parse(make_deploy_bundle(p, o).file("manifest.json"));
  CHECK(m["design"]["orientation_deg"] == nlohmann::json::array({0.0, 90.0, 180.0, 270.0}));
  CHECK(m["design"]["source"] == design.string());
}

TEST_CASE(
    "deploy bundle: writing replaces an old bundle whole, runner executable, nothing left beside "
    "it") {
  const fs::path dir = test::temp_dir("deploy_bundle_write") / "bundle";
  write_deploy_bundle(dir, make_deploy_bundle(snake(), {}));
  CHECK(fs::exists(dir / "schedule.csv"));
  DeployOptions o;
  o.policy_file = test::data_path("deploy/policy_tiny.json").string();
  write_deploy_bundle(dir, make_deploy_bundle(snake(), o));
  CHECK_FALSE(fs::exists(dir / "schedule.csv"));  // replaced, not merged
  CHECK(fs::exists(dir / "policy.json"));
  CHECK((fs::status(dir / "run.py").permissions() & fs::perms::owner_exec) != fs::perms::none);
  CHECK(siblings(dir).empty());
}

TEST_CASE(
    "deploy bundle: a non-bundle directory or a file at --out is refused and left untouched") {
  const fs::path dir = test::temp_dir("deploy_bundle_refuse") / "mine";
  write_file_atomic(dir / "thesis.tex", "keep me");
  CHECK_THAT(test::error_of([&] { write_deploy_bundle(dir, make_deploy_bundle(snake(), {})); }),
             Catch::Contains("non-empty directory without manifest.json"));
  CHECK(read_file(dir / "thesis.tex") == "keep me");
  CHECK(siblings(dir).empty());
  const fs::path file = dir.parent_path() / "plain";
  write_file_atomic(file, "x");
  CHECK_THAT(test::error_of([&] { write_deploy_bundle(file, make_deploy_bundle(snake(), {})); }),
             Catch::Contains("--out exists and is not a directory"));
}
