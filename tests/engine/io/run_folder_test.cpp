// The run monitor's view of a run folder: every file optional, changed files
// re-read (by mtime or size) while a run is writing them, a half-written
// last CSV line ignored, bad files keep their last good content.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "engine/io/run_folder.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

TEST_CASE("run folder: the synthetic run reads its curves, design history and summary") {
  RunFolder f(test::data_path("runs/tiny_run"));
  CHECK(f.refresh());
  REQUIRE(f.curves.table);
  CHECK(f.curves.table->columns.front() == "control_steps");
  CHECK(f.curves.table->rows.size() == 6);
  REQUIRE(f.history.table);
  CHECK(orientation_columns(*f.history.table) == std::vector<int>{2, 3, 4});
  CHECK(f.summary.text.find("best_score") != std::string::npos);
  CHECK(f.has_project());
  CHECK(f.missing() == std::vector<std::string>{"eval.json"});
  CHECK(f.problems().empty());
  CHECK_FALSE(f.refresh());  // nothing changed since
}

TEST_CASE("run folder: a file that appears, grows or breaks is noticed on the next refresh") {
  const fs::path dir = test::temp_dir("run_folder_live");
  RunFolder f(dir);
  CHECK_FALSE(f.refresh());  // an empty folder is fine
  CHECK_FALSE(f.curves.table);
  CHECK(f.missing().size() == 5);

  write_file_atomic(dir / "curves.csv", "step,reward\n0,1\n1,2\n2,");  // writer mid-row
  CHECK(f.refresh());
  REQUIRE(f.curves.table);
  CHECK(f.curves.table->rows.size() == 2);
  CHECK(f.curves.error.empty());

  write_file_atomic(dir / "curves.csv", "step,reward\n0,1\n1,2\n2,3\n3,5\n");  // size changes
  CHECK(f.refresh());
  CHECK(f.curves.table->rows.size() == 4);

  write_file_atomic(dir / "curves.csv", "step,reward\n0,1\n1,2,9\n");  // a broken row
  CHECK(f.refresh());
  CHECK(f.curves.table->rows.size() == 4);  // the last good table is kept
  CHECK(f.curves.error.find("curves.csv:3") != std::string::npos);
  CHECK(f.problems().size() == 1);

  write_file_atomic(dir / "eval.json", "{\"mean_score\": 0.5}");
  CHECK(f.refresh());
  CHECK(f.eval.text.find("mean_score") != std::string::npos);
  fs::remove(dir / "eval.json");
  CHECK(f.refresh());
  CHECK(f.eval.text.empty());
}

TEST_CASE(
    "run folder: a batch folder's summary.md and significance.md are read as text, not required") {
  const fs::path dir = test::temp_dir("run_folder_batch");
  RunFolder f(dir);
  f.refresh();
  const size_t missing = f.missing().size();
  write_file_atomic(dir / "summary.md", "# Batch b\n");
  write_file_atomic(dir / "significance.md", "| method | n |\n");
  CHECK(f.refresh());
  CHECK(f.batch_summary.text == "# Batch b\n");
  CHECK(f.significance.text == "| method | n |\n");
  CHECK(f.missing().size() == missing);  // a plain run folder is not expected to have them
}
