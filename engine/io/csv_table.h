// A numeric CSV table with a header row (run outputs: trajectories, design
// histories, learning curves). Cells that are not numbers read as NaN and
// mark their column as non-numeric.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace squama {

struct CsvTable {
  std::string file;                       // for messages
  std::vector<std::string> columns;       // header names, trimmed
  std::vector<std::vector<double>> rows;  // one value per column
  std::vector<bool> numeric;              // per column: every cell is a number
  std::vector<int> row_lines;             // source line of each row

  // The text of every cell that is not a number, keyed by row * columns + column
  // in file order (numeric tables store nothing here).
  std::vector<std::pair<long long, std::string>> texts;
  int column(const std::string& name) const;  // -1 if absent
  std::vector<double> values(int column) const;
  // A non-numeric cell's text ("" for a number).
  const std::string& text(int row, int column) const;
};

// Parses CSV text. Throws UserError (file:line) for a missing header, a row
// with the wrong number of cells, or duplicate column names.
CsvTable parse_csv(const std::string& text, const std::string& file);
CsvTable read_csv(const std::string& file);

}  // namespace squama
