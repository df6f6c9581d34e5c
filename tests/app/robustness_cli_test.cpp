// `squama robustness` with the real binary: files written, and with no
// perturbation the nominal rotation is what `squama simulate` measures.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "engine/util/atomic_file.h"
#include "png_probe.h"
#include "test_paths.h"

using squama::read_file;
using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

TEST_CASE(
    "robustness cli: zero perturbation equals squama simulate of the design, files and a "
    "histogram") {
  const fs::path dir = squama::test::temp_dir("robustness_cli");
  squama::write_file_atomic(dir / "d.json", "{\"orientation_deg\": [170, 287, 272]}");
  const std::string spin = shell_arg(squama::test::project_path("three_link_spin.toml"));
  auto r = run_squama("robustness " + spin + " --design " + shell_arg(dir / "d.json") +
                      " --perturb-deg 0 --trials 2 --workers 2 --out " + shell_arg(dir / "zero"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "zero" / "robustness.json"));
  REQUIRE(run_squama("simulate " + spin + " --design " + shell_arg(dir / "d.json") + " --out " +
                     shell_arg(dir / "sim"))
              .exit_code == 0);
  const nlohmann::json s = nlohmann::json::parse(read_file(dir / "sim" / "summary.json"));
  CHECK(j["nominal_rotation_deg"].get<double>() ==
        Approx(std::abs(s["heading_change_deg"].get<double>())));
  CHECK(j["mean_rotation_deg"] == j["nominal_rotation_deg"]);
  CHECK(j["std_rotation_deg"] == 0.0);
  CHECK(fs::is_regular_file(dir / "zero" / "trials.csv"));
  const squama::test::Png png = squama::test::load_png(dir / "zero" / "histogram.png");
  CHECK(png.width == 1000);

  r = run_squama("robustness " + spin + " --design " + shell_arg(dir / "d.json") +
                 " --perturb-deg 10 --trials 4 --seed 3 --out " + shell_arg(dir / "ten"));
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("% of nominal"));
  const nlohmann::json t = nlohmann::json::parse(read_file(dir / "ten" / "robustness.json"));
  CHECK(t["trials"] == 4);
  CHECK(t["std_rotation_deg"].get<double>() > 0.0);
}

TEST_CASE("robustness cli: a navigation project exits 2 naming it, and writes nothing") {
  const fs::path dir = squama::test::temp_dir("robustness_cli_bad");
  const auto r =
      run_squama("robustness " + shell_arg(squama::test::project_path("three_link_nav.toml")) +
                 " --out " + shell_arg(dir / "out"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("three_link_nav.toml"));
  CHECK_FALSE(fs::exists(dir / "out"));
}
