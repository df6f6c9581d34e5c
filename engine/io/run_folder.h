// A run folder as the run monitor sees it, re-read while the run is going.
// Every file is optional:
//   project.toml         the project as run
//   curves.csv           learning curves; first column = x (control steps or iteration)
//   design_history.csv   iteration, score, <link>_deg..., tr_side_deg (trust-region side)
//   summary.json, eval.json
//   summary.md, significance.md   a batch folder's reports (squama batch), shown as text
// A file that cannot be read keeps its last good content and reports why;
// a CSV's unfinished last line (no newline yet) is ignored.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/csv_table.h"
#include "engine/io/watched_file.h"

namespace squama {

struct RunCsv {
  WatchedFile file;
  std::optional<CsvTable> table;
  std::string error;  // "" = the last read succeeded
};

struct RunText {
  WatchedFile file;
  std::string text;  // JSON pretty-printed; Markdown as written
  std::string error;
};

class RunFolder {
 public:
  explicit RunFolder(std::filesystem::path dir);

  const std::filesystem::path& dir() const { return dir_; }
  bool has_project() const;
  std::filesystem::path project_file() const { return dir_ / "project.toml"; }
  // Re-reads the files whose mtime or size changed; true when any did.
  bool refresh();

  RunCsv curves, history;
  RunText summary, eval;
  RunText batch_summary, significance;  // only a batch folder has them

  // "name: message" for every file that failed to read.
  std::vector<std::string> problems() const;
  // Names of the expected files that are absent (a batch folder, one with
  // sweep.toml, expects its reports).
  std::vector<std::string> missing() const;

 private:
  std::filesystem::path dir_;
};

// Reads CSV text, dropping an unfinished last line (a writer mid-append).
CsvTable parse_growing_csv(const std::string& text, const std::string& file);

// The design columns of design_history.csv: every column named `*_deg`.
std::vector<int> orientation_columns(const CsvTable& history);

}  // namespace squama
