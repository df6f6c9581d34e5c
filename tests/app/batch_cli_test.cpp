// `squama batch` end to end with the real binary: the shipped smoke sweeps
// run and report, a killed batch resumes to the uninterrupted results, and
// bad input exits 2 naming the file.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "engine/io/csv_table.h"
#include "engine/scene/palette.h"
#include "engine/util/atomic_file.h"
#include "png_probe.h"
#include "test_paths.h"

using squama::read_file;
using squama::test::run_command;
using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

namespace {

fs::path sweep(const std::string& name) {
  return squama::test::project_path("sweeps") / name;
}

// design_history.csv without its wall_seconds column (the last one).
std::string without_wall(const fs::path& csv) {
  std::istringstream in(read_file(csv));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

std::vector<fs::path> run_dirs(const fs::path& batch) {
  std::vector<fs::path> dirs;
  for (const auto& e : fs::recursive_directory_iterator(batch / "runs"))
    if (e.is_directory() && fs::exists(e.path() / "run.json"))
      dirs.push_back(fs::relative(e.path(), batch));
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

}  // namespace

TEST_CASE(
    "batch cli: spin_smoke runs 9 design searches and writes the summary a direct run agrees "
    "with") {
  const fs::path out = squama::test::temp_dir("batch_spin") / "b";
  const auto r = run_squama("batch " + shell_arg(sweep("spin_smoke.toml")) + " --jobs 2 --out " +
                            shell_arg(out));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("9/9 done, 0 running, 0 left"));
  for (const char* f :
       {"summary.csv", "summary.md", "curves.csv", "curves.png", "significance.md", "sweep.toml"})
    CHECK(fs::is_regular_file(out / f));
  // The chart shows every method's band and line: the three series colours appear.
  const squama::test::Png png = squama::test::load_png(out / "curves.png");
  CHECK(png.width == 1000);
  int colours_found = 0;
  for (int i = 0; i < 3; ++i) {
    const squama::scene::Color c = squama::scene::palette::series(i);
    bool found = false;
    for (int y = 0; y < png.height && !found; y += 2)
      for (int x = 0; x < png.width && !found; x += 2) {
        const unsigned char* p = png.at(x, y);
        found = std::abs(p[0] - c.r) + std::abs(p[1] - c.g) + std::abs(p[2] - c.b) < 30;
      }
    colours_found += found;
  }
  CHECK(colours_found == 3);
  const squama::CsvTable t = squama::read_csv((out / "summary.csv").string());
  REQUIRE(t.rows.size() == 9);
  for (const auto& row : t.rows) CHECK(row[t.column("finished")] == 1.0);
  // The batch's run is the run `squama design` makes with the same options.
  const fs::path direct = squama::test::temp_dir("batch_spin_direct");
  REQUIRE(run_squama("design " + shell_arg(squama::test::project_path("three_link_spin.toml")) +
                     " --method bo --seed 2 --evaluations 12 --workers 1 --out " +
                     shell_arg(direct))
              .exit_code == 0);
  CHECK(read_file(out / "runs/three_link_spin/bo_s2/best_design.json") ==
        read_file(direct / "best_design.json"));
  CHECK_THAT(read_file(out / "significance.md"), Catch::Contains("| random | 3 |"));
}

TEST_CASE("batch cli: a batch killed mid-run resumes to the same per-run results") {
  const fs::path whole = squama::test::temp_dir("batch_kill_whole") / "b";
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(run_squama("batch " + shell_arg(sweep("spin_smoke.toml")) + " --jobs 2 --out " +
                     shell_arg(whole))
              .exit_code == 0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const fs::path part = squama::test::temp_dir("batch_kill_part") / "b";
  run_command("timeout --signal=KILL " + std::to_string(0.4 * wall) + " " +
              shell_arg(squama::test::squama_binary()) + " batch " +
              shell_arg(sweep("spin_smoke.toml")) + " --jobs 2 --out " + shell_arg(part) +
              " >/dev/null 2>&1");
  const size_t finished_before = run_dirs(part).size();
  INFO("killed after " << 0.4 * wall << " s with " << finished_before << " runs finished");
  CHECK(finished_before < 9);
  // No orphan keeps writing after the kill: children die with the batch.
  // ("[/]tmp/..." so that pgrep's own shell, whose command line holds the pattern, does not match
  // it.)
  const std::string runs = (part / "runs").string();
  const auto orphans = run_command("sleep 0.5; pgrep -f -c '[" + runs.substr(0, 1) + "]" +
                                   runs.substr(1) + "' || true");
  CHECK(orphans.output == "0\n");
  // --summarize reports the finished runs and runs nothing.
  const auto interim = run_squama("batch " + shell_arg(sweep("spin_smoke.toml")) +
                                  " --summarize --out " + shell_arg(part));
  INFO(interim.output);
  REQUIRE(interim.exit_code == 0);
  CHECK(run_dirs(part).size() == finished_before);
  CHECK_THAT(read_file(part / "summary.md"),
             Catch::Contains(std::to_string(finished_before) + " of 9 runs finished"));
  const auto again = run_squama("batch " + shell_arg(sweep("spin_smoke.toml")) +
                                " --jobs 2 --resume --out " + shell_arg(part));
  INFO(again.output);
  REQUIRE(again.exit_code == 0);
  REQUIRE(run_dirs(part) == run_dirs(whole));
  for (const fs::path& d : run_dirs(whole)) {
    INFO(d);
    CHECK(without_wall(part / d / "design_history.csv") ==
          without_wall(whole / d / "design_history.csv"));
    CHECK(read_file(part / d / "best_design.json") == read_file(whole / d / "best_design.json"));
  }
  CHECK(read_file(part / "summary.md") == read_file(whole / "summary.md"));
}

TEST_CASE(
    "batch cli: an existing batch needs --resume, a changed sweep is refused, bad sweeps exit 2") {
  const fs::path dir = squama::test::temp_dir("batch_errors");
  const fs::path s = dir / "s.toml";
  const std::string text = "[batch]\ncommand = \"design\"\nprojects = [\"" +
                           squama::test::project_path("three_link_spin.toml").string() +
                           "\"]\nmethods = [\"random\"]\nseeds = [1]\n[options]\nevaluations = 3\n";
  squama::write_file_atomic(s, text);
  REQUIRE(
      run_squama("batch " + shell_arg(s) + " --jobs 1 --out " + shell_arg(dir / "b")).exit_code ==
      0);
  auto r = run_squama("batch " + shell_arg(s) + " --out " + shell_arg(dir / "b"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output,
             Catch::Contains("holds a batch already (sweep.toml); --resume continues it"));
  squama::write_file_atomic(s,
                            text + "[[override]]\nmethod = \"random\"\noptions = { batch = 1 }\n");
  r = run_squama("batch " + shell_arg(s) + " --resume --out " + shell_arg(dir / "b"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("differs from the sweep this batch started with"));
  squama::write_file_atomic(s, "[batch]\nprojects = []\n");
  r = run_squama("batch " + shell_arg(s) + " --out " + shell_arg(dir / "c"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("s.toml:2: batch.projects: list at least one project file"));
  CHECK_FALSE(fs::exists(dir / "c"));
  squama::write_file_atomic(s, text);
  r = run_squama("batch " + shell_arg(s) + " --summarize --out " + shell_arg(dir / "c"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("holds no batch (no sweep.toml)"));
  CHECK_FALSE(fs::exists(dir / "c"));
  // A run that fails (an option design rejects) is named with its log; the batch exits 2.
  squama::write_file_atomic(
      s, text + "[[override]]\nmethod = \"random\"\noptions = { evaluations = 0 }\n");
  r = run_squama("batch " + shell_arg(s) + " --out " + shell_arg(dir / "d"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("some runs failed"));
  CHECK_THAT(r.output, Catch::Contains("random_s1.log"));
  CHECK(fs::is_regular_file(dir / "d" / "summary.md"));
}

TEST_CASE("batch cli: fig6_smoke co-designs the I robot with every method and writes every file") {
  const fs::path out = squama::test::temp_dir("batch_fig6_smoke") / "b";
  const auto r = run_squama("batch " + shell_arg(sweep("fig6_smoke.toml")) + " --jobs 2 --out " +
                            shell_arg(out));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const squama::CsvTable t = squama::read_csv((out / "summary.csv").string());
  REQUIRE(t.rows.size() == 12);
  for (const auto& row : t.rows) CHECK(row[t.column("finished")] == 1.0);
  const std::string sig = read_file(out / "significance.md");
  for (const char* m : {"bo_rl", "random_rl", "fixed_rl", "bodygen_mlp", "command"})
    CHECK_THAT(sig, Catch::Contains(std::string("| ") + m + " | 2 |"));
  const squama::CsvTable curves = squama::read_csv((out / "curves.csv").string());
  CHECK(curves.rows.size() >= 6 * 2);  // every method, at least two rounds
  CHECK(fs::is_regular_file(out / "curves.png"));
  CHECK(fs::is_regular_file(
      out / "runs/robot_i_nav/command_s1/proposer/round_1.json"));  // the example proposer ran
}
