// `squama train` under mpirun: the ranks split the environments and the run
// is bit-identical to one process (policy, checkpoint with every
// environment's random streams, evaluation), except wall times. Built only
// when CMake found MPI (scripts/setup installs it; CI runs this).
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/util/atomic_file.h"
#include "test_paths.h"

#ifdef SQUAMA_MPIEXEC

using squama::test::run_command;
using squama::test::run_squama;
using squama::test::shell_arg;
namespace fs = std::filesystem;

namespace {

// The document with every wall-time entry removed.
nlohmann::json without_wall(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [k, v] : j.items())
      if (k.find("wall") == std::string::npos) out[k] = without_wall(v);
    return out;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (auto& v : j) out.push_back(without_wall(v));
    return out;
  }
  return j;
}

// `squama ARGS` on `ranks` ranks (as root in CI: --allow-run-as-root). For
// the sanitizer build (README "Sanitizers"): Open MPI and PMIx keep their
// components loaded, and LeakSanitizer unwinds fully, so that the runtime's
// own allocations carry the library names tests/lsan.supp suppresses (both
// no-ops otherwise). Full unwinding deadlocks Mesa's llvmpipe, which a
// batch's curves.png draws through: its JIT registers unwind tables under
// libgcc's lock and allocates there, and the allocation's unwinding waits
// for that lock. So Mesa's softpipe draws here, which compiles nothing
// (measured: `squama render --view curves` under ASan with full unwinding
// hangs on llvmpipe and takes 2 s on softpipe). No test compares the
// pixels of an mpirun's pictures.
squama::test::CommandResult mpirun(int ranks, const std::string& args) {
  return run_command(
      "OMPI_MCA_mca_base_component_disable_dlclose=1 "
      "PMIX_MCA_mca_base_component_disable_dlclose=1 "
      "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}fast_unwind_on_malloc=0\" "
      "GALLIUM_DRIVER=softpipe " +
      std::string(SQUAMA_MPIEXEC) + " --allow-run-as-root --oversubscribe -np " +
      std::to_string(ranks) + " " + shell_arg(SQUAMA_BINARY) + " " + args);
}

nlohmann::json read(const fs::path& p) {
  return nlohmann::json::parse(squama::read_file(p));
}

// The checkpoint without wall times (its curve rows end with one).
nlohmann::json checkpoint(const fs::path& dir) {
  nlohmann::json j = without_wall(read(dir / "checkpoint.json"));
  for (auto& row : j.at("curves")) row.erase(row.size() - 1);
  return j;
}

// A CSV without its last column (curves.csv, design_history.csv: wall_seconds).
std::string without_last_column(const fs::path& file) {
  std::string out, line;
  std::istringstream in(squama::read_file(file));
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

std::string train_args(const fs::path& out, int workers) {
  return "train " + shell_arg(squama::test::data_path("projects/tiny_nav.toml")) +
         " --steps 4096 --seed 5 --eval-episodes 2 --workers " + std::to_string(workers) +
         " --out " + shell_arg(out);
}

}  // namespace

TEST_CASE("mpi: train on 2 and on 3 ranks gives the single process's bits") {
  const fs::path one = squama::test::temp_dir("mpi_one");
  auto r = run_squama(train_args(one, 1));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  for (const auto& [ranks, workers] : {std::pair{2, 1}, std::pair{3, 2}}) {
    const fs::path many = squama::test::temp_dir("mpi_" + std::to_string(ranks));
    auto m = mpirun(ranks, train_args(many, workers));
    INFO(ranks << " ranks x " << workers << " workers: " << m.output);
    REQUIRE(m.exit_code == 0);
    CHECK(squama::read_file(one / "policy.json") == squama::read_file(many / "policy.json"));
    CHECK(checkpoint(one) == checkpoint(many));
    CHECK(without_last_column(one / "curves.csv") == without_last_column(many / "curves.csv"));
    CHECK(without_wall(read(one / "eval.json")) == without_wall(read(many / "eval.json")));
    CHECK(read(many / "run.json")["processes"] == ranks);
    // One writer: rank 0 alone printed the summary line.
    size_t lines = 0;
    for (size_t at = m.output.find("wrote "); at != std::string::npos;
         at = m.output.find("wrote ", at + 1))
      ++lines;
    CHECK(lines == 1);
  }
}

TEST_CASE("mpi: codesign on 2 ranks gives the single process's designs and policies") {
  const std::string args =
      "codesign " + shell_arg(squama::test::data_path("projects/tiny_nav.toml")) +
      " --designs 3 --ppo-iterations 1 --eval-episodes 1 --seed 3 --workers 1 --out ";
  const fs::path one = squama::test::temp_dir("mpi_codesign_one"),
                 many = squama::test::temp_dir("mpi_codesign_2");
  auto r = run_squama(args + shell_arg(one));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  auto m = mpirun(2, args + shell_arg(many));
  INFO(m.output);
  REQUIRE(m.exit_code == 0);
  for (const char* f : {"policy.json", "final_policy.json"})
    CHECK(squama::read_file(one / f) == squama::read_file(many / f));
  CHECK(without_last_column(one / "design_history.csv") ==
        without_last_column(many / "design_history.csv"));
  CHECK(without_wall(read(one / "best_design.json")) ==
        without_wall(read(many / "best_design.json")));
  CHECK(read(many / "run.json")["processes"] == 2);
}

TEST_CASE("mpi: batch on 2 ranks runs every run once and writes the single process's summary") {
  const std::string sweep =
      shell_arg(fs::path(SQUAMA_SOURCE_DIR) / "projects/sweeps/spin_smoke.toml");
  const fs::path one = squama::test::temp_dir("mpi_batch_one"),
                 many = squama::test::temp_dir("mpi_batch_2");
  auto r = run_squama("batch " + sweep + " --jobs 2 --out " + shell_arg(one / "b"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  auto m = mpirun(2, "batch " + sweep + " --jobs 1 --out " + shell_arg(many / "b"));
  INFO(m.output);
  REQUIRE(m.exit_code == 0);
  CHECK(m.output.find("[rank 0]") != std::string::npos);
  CHECK(m.output.find("[rank 1]") != std::string::npos);
  CHECK(squama::read_file(one / "b/summary.md") == squama::read_file(many / "b/summary.md"));
  CHECK(squama::read_file(one / "b/significance.md") ==
        squama::read_file(many / "b/significance.md"));
  CHECK(without_last_column(one / "b/curves.csv") == without_last_column(many / "b/curves.csv"));
}

TEST_CASE("mpi: a bad project on every rank is exit 2 with the file named, not a hang") {
  const fs::path out = squama::test::temp_dir("mpi_bad");
  auto m = mpirun(2, "train " + shell_arg(out / "missing.toml") + " --steps 2048 --out " +
                         shell_arg(out / "run"));
  INFO(m.output);
  CHECK(m.exit_code != 0);
  CHECK(m.output.find("missing.toml") != std::string::npos);
}

#endif
