// `squama grid` with the real binary: the files, and scores equal to
// `squama simulate` of the same designs.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "engine/io/csv_table.h"
#include "engine/util/atomic_file.h"
#include "png_probe.h"
#include "test_paths.h"

using squama::read_file;
using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

TEST_CASE(
    "grid cli: a 120 deg grid of the spin project, its best design and heat map, scores are "
    "simulate's") {
  const fs::path dir = squama::test::temp_dir("grid_cli");
  const std::string spin = shell_arg(squama::test::project_path("three_link_spin.toml"));
  const auto r =
      run_squama("grid " + spin + " --step-deg 120 --workers 2 --out " + shell_arg(dir / "g"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const squama::CsvTable t = squama::read_csv((dir / "g" / "grid.csv").string());
  REQUIRE(t.rows.size() == 27);
  const nlohmann::json best = nlohmann::json::parse(read_file(dir / "g" / "best_design.json"));
  double top = -1e300;
  for (const auto& row : t.rows) top = std::max(top, row[t.column("score")]);
  CHECK(best["score"].get<double>() == Approx(top).epsilon(1e-9));  // grid.csv holds 10 digits
  CHECK(squama::test::load_png(dir / "g" / "heatmap.png").width == 900);
  // Two rows re-simulated: the rotation simulate reports is the grid's score (objective
  // rotation_deg).
  for (int k : {5, 22}) {
    const auto& row = t.rows[static_cast<size_t>(k)];
    squama::write_file_atomic(dir / "d.json", "{\"orientation_deg\": [" + std::to_string(row[1]) +
                                                  ", " + std::to_string(row[2]) + ", " +
                                                  std::to_string(row[3]) + "]}");
    REQUIRE(run_squama("simulate " + spin + " --design " + shell_arg(dir / "d.json") + " --out " +
                       shell_arg(dir / "s"))
                .exit_code == 0);
    const nlohmann::json s = nlohmann::json::parse(read_file(dir / "s" / "summary.json"));
    CHECK(std::abs(s["heading_change_deg"].get<double>()) ==
          Approx(row[t.column("score")]).epsilon(1e-8));
  }
}

TEST_CASE("grid cli: a step that does not divide 360 or a navigation project exits 2") {
  const fs::path dir = squama::test::temp_dir("grid_cli_bad");
  auto r = run_squama("grid " + shell_arg(squama::test::project_path("three_link_spin.toml")) +
                      " --step-deg 7 --out " + shell_arg(dir / "a"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("--step-deg 7: must divide 360 deg"));
  r = run_squama("grid " + shell_arg(squama::test::project_path("three_link_nav.toml")) +
                 " --out " + shell_arg(dir / "b"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("needs \"open_loop\""));
}
