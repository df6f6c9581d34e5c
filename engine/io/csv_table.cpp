#include "engine/io/csv_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r\"");
  size_t b = s.find_last_not_of(" \t\r\"");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& row) {
  std::vector<std::string> cells;
  std::stringstream in(row);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!row.empty() && row.back() == ',') cells.push_back("");
  return cells;
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

const std::string& CsvTable::text(int row, int c) const {
  static const std::string none;
  const long long key = static_cast<long long>(row) * static_cast<long long>(columns.size()) + c;
  auto it = std::lower_bound(
      texts.begin(), texts.end(), key,
      [](const std::pair<long long, std::string>& e, long long k) { return e.first < k; });
  return it != texts.end() && it->first == key ? it->second : none;
}

std::vector<double> CsvTable::values(int c) const {
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r[c]);
  return v;
}

CsvTable parse_csv(const std::string& text, const std::string& file) {
  CsvTable t;
  t.file = file;
  std::stringstream in(text);
  std::string row;
  int line = 0;
  while (std::getline(in, row)) {
    ++line;
    if (trim(row).empty() || row[0] == '#') continue;
    std::vector<std::string> cells = split(row);
    if (t.columns.empty()) {
      std::set<std::string> seen;
      for (const auto& c : cells)
        if (!seen.insert(c).second)
          throw_user_error(file, line, "header", fmt::format("duplicate column '{}'", c));
      t.columns = cells;
      t.numeric.assign(cells.size(), true);
      continue;
    }
    if (cells.size() != t.columns.size())
      throw_user_error(file, line, "",
                       fmt::format("row has {} cells but the header has {} columns", cells.size(),
                                   t.columns.size()));
    std::vector<double> values(cells.size());
    for (size_t c = 0; c < cells.size(); ++c) {
      if (!parse_number(cells[c], values[c])) {
        values[c] = std::numeric_limits<double>::quiet_NaN();
        t.numeric[c] = false;
        if (!cells[c].empty())
          t.texts.emplace_back(
              static_cast<long long>(t.rows.size()) * static_cast<long long>(cells.size()) +
                  static_cast<long long>(c),
              cells[c]);
      }
    }
    t.rows.push_back(std::move(values));
    t.row_lines.push_back(line);
  }
  if (t.columns.empty()) throw_user_error(file, 0, "", "empty CSV file: expected a header row");
  return t;
}

CsvTable read_csv(const std::string& file) {
  return parse_csv(read_file(file), file);
}

}  // namespace squama
