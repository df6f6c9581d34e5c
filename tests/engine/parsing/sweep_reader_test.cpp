#include "engine/parsing/sweep_reader.h"

#include <catch2/catch.hpp>

#include <filesystem>

#include "engine/parsing/project_reader.h"
#include "engine/util/atomic_file.h"
#include "scale_library_fixture.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

// A sweep file in projects/sweeps/ (so "../three_link_spin.toml" resolves), read from text.
Sweep sweep(const std::string& text) {
  return read_sweep_text(text, (test::source_dir() / "projects" / "sweeps" / "test.toml").string());
}

std::string error_of_sweep(const std::string& text) {
  return test::error_of([&] { sweep(text); });
}

const std::string kHead =
    "[batch]\ncommand = \"design\"\nprojects = [\"../three_link_spin.toml\"]\nmethods = "
    "[\"trust_region\", "
    "\"bo\"]\nseeds = [1, 2]\n";

}  // namespace

TEST_CASE("sweep reader: the shipped sweeps read, projects resolved against the sweep's folder") {
  const Sweep s = read_sweep((test::project_path("sweeps") / "spin_smoke.toml").string());
  CHECK(s.name == "spin_smoke");
  CHECK(s.command == "design");
  REQUIRE(s.projects.size() == 1);
  CHECK(fs::equivalent(s.projects[0], test::project_path("three_link_spin.toml")));
  CHECK(s.methods == std::vector<std::string>{"trust_region", "bo", "random"});
  CHECK(s.seeds == std::vector<std::uint64_t>{1, 2, 3});
  CHECK(s.default_method == "trust_region");
  CHECK(s.metric == "score");
  CHECK(s.curve == "best_score");
  REQUIRE(s.options.size() == 1);
  CHECK(option_arguments(s.options[0].first, s.options[0].second) == "--evaluations 12");
  const Sweep f = read_sweep((test::project_path("sweeps") / "fig6_smoke.toml").string());
  CHECK(f.command == "codesign");
  CHECK(f.metric == "speed_m_s");
  CHECK(f.curve == "speed_m_s");
  REQUIRE(f.overrides.size() == 2);
  CHECK(f.overrides[1].method == "command");
  // {sweep_dir} became the sweep's absolute folder.
  const std::string cmd = f.overrides[1].set[0].second.string;
  CHECK(cmd.find("{sweep_dir}") == std::string::npos);
  CHECK(cmd.find(fs::absolute(test::project_path("sweeps")).lexically_normal().string()) !=
        std::string::npos);
  // The delivery study: its fixed_rl runs start from seeded random designs.
  const Sweep d = read_sweep((test::project_path("sweeps") / "delivery.toml").string());
  CHECK(d.projects.size() == 5);
  CHECK(d.methods == std::vector<std::string>{"trust_region", "fixed_rl"});
  CHECK(d.seeds.size() == 5);
  REQUIRE(d.overrides.size() == 1);
  CHECK(d.overrides[0].method == "fixed_rl");
  REQUIRE(d.overrides[0].options.size() == 1);
  CHECK(option_arguments(d.overrides[0].options[0].first, d.overrides[0].options[0].second) == "--random-start");
}

TEST_CASE(
    "sweep reader: options become arguments in file order, flags, numbers and strings quoted") {
  const Sweep s = sweep(kHead +
                        "[options]\nevaluations = 8\nbatch = 4\ndesign = \"it's.json\"\nverbose = "
                        "true\nquiet = false\n");
  REQUIRE(s.options.size() == 5);
  CHECK(s.options[0].first == "evaluations");
  CHECK(s.options[1].first == "batch");
  CHECK(option_arguments(s.options[2].first, s.options[2].second) == "--design 'it'\\''s.json'");
  CHECK(option_arguments(s.options[3].first, s.options[3].second) == "--verbose");
  CHECK(option_arguments(s.options[4].first, s.options[4].second) == "");
  CHECK(option_arguments("side", {SweepValue::Kind::number, 0.25, 0, false, ""}) == "--side 0.25");
}

TEST_CASE("sweep reader: bad sweeps name the file, line and field") {
  CHECK_THAT(error_of_sweep("[batch]\ncommand = \"design\"\n"),
             Catch::Contains("test.toml:1: batch.projects"));
  CHECK_THAT(error_of_sweep(kHead + "metrik = \"x\"\n"),
             Catch::Contains("test.toml:6: batch.metrik: unknown key"));
  CHECK_THAT(error_of_sweep(kHead + "metrik = \"x\"\n"), Catch::Contains("did you mean 'metric'"));
  CHECK_THAT(
      error_of_sweep(
          "[batch]\nprojects = [\"../nope.toml\"]\nmethods = [\"trust_region\"]\nseeds = [1]\n"),
      Catch::Contains("test.toml:2: batch.projects: no project file"));
  CHECK_THAT(
      error_of_sweep(kHead + "[options]\nseed = 3\n"),
      Catch::Contains("test.toml:7: options.seed: --seed is set by squama batch for every run"));
  CHECK_THAT(error_of_sweep(kHead + "[options]\n\"--designs\" = 3\n"),
             Catch::Contains("without dashes"));
  CHECK_THAT(error_of_sweep("[batch]\nprojects = [\"../three_link_spin.toml\"]\nmethods = "
                            "[\"fixed_rl\"]\nseeds = [1, 1]\n"),
             Catch::Contains("seed 1 is listed twice"));
  CHECK_THAT(error_of_sweep("[batch]\nprojects = [\"../three_link_nav.toml\"]\nmethods = "
                            "[\"evolution\"]\nseeds = [1]\n"),
             Catch::Contains("batch.methods: unknown co-design method 'evolution'"));
  CHECK_THAT(error_of_sweep(kHead + "default_method = \"random\"\n"),
             Catch::Contains("'random' is not one of the methods 'trust_region' or 'bo'"));
  CHECK_THAT(error_of_sweep(kHead + "[[override]]\nmethod = \"nlopt\"\noptions = { batch = 1 }\n"),
             Catch::Contains("override[1].method: 'nlopt' is not one of the methods"));
  CHECK_THAT(error_of_sweep(kHead + "[[override]]\nmethod = \"bo\"\n"),
             Catch::Contains("needs options"));
  CHECK_THAT(error_of_sweep(kHead + "seeds2 = 1\n[[override]\n"), Catch::Contains("test.toml:7"));
  CHECK_THAT(error_of_sweep(kHead + "[options]\nbatch = [1, 2]\n"),
             Catch::Contains("options.batch: expected a number, a boolean or a string"));
}

TEST_CASE("sweep reader: set overrides make a project copy that the project reader accepts") {
  const std::string text = project_with_settings(
      test::project_path("three_link_spin.toml").string(),
      {{"optimizer.trust_region.side_init_deg", {SweepValue::Kind::number, 30.0, 0, false, ""}},
       {"simulation.duration", {SweepValue::Kind::number, 2.5, 0, false, ""}},
       {"optimizer.seed", {SweepValue::Kind::integer, 0, 17, false, ""}}});
  const auto dir = test::temp_dir("sweep_set");
  write_file_atomic(dir / "p.toml", text);
  const Project p = read_project((dir / "p.toml").string(), test::shipped_scales());
  CHECK(p.optimizer.trust_region.side_init == Approx(30.0 * std::acos(-1.0) / 180.0));
  CHECK(p.sim.duration == 2.5);
  CHECK(p.optimizer.seed == 17);
  CHECK(p.links.size() == 3);  // everything else kept
  CHECK_THAT(test::error_of([] {
               project_with_settings(
                   test::project_path("three_link_spin.toml").string(),
                   {{"simulation", {SweepValue::Kind::number, 1.0, 0, false, ""}}});
             }),
             Catch::Contains("simulation: names a table"));
}
