#include "engine/io/csv_table.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "test_paths.h"

using namespace squama;

TEST_CASE(
    "csv table: a header and numeric rows read with their source lines, comments and blanks "
    "skipped") {
  const CsvTable t = parse_csv("# a comment\nt, x ,\"y\"\n0,1.5,-2e-3\n\n1,2.5,3\n", "run.csv");
  REQUIRE(t.columns == std::vector<std::string>{"t", "x", "y"});
  REQUIRE(t.rows.size() == 2);
  CHECK(t.row_lines == std::vector<int>{3, 5});
  CHECK(t.column("y") == 2);
  CHECK(t.column("z") == -1);
  CHECK(t.values(2) == std::vector<double>{-2e-3, 3.0});
  CHECK(t.numeric == std::vector<bool>{true, true, true});
}

TEST_CASE("csv table: a cell that is not a number reads as NaN and marks only its column") {
  const CsvTable t = parse_csv("name,score\nrearward,1\n,2\nleft,x3\n", "h.csv");
  CHECK(t.numeric == std::vector<bool>{false, false});
  CHECK(std::isnan(t.rows[0][0]));
  CHECK(t.rows[0][1] == 1.0);
  CHECK(std::isnan(t.rows[2][1]));    // "x3": trailing garbage is not a number
  CHECK(t.text(0, 0) == "rearward");  // non-numeric cells keep their text
  CHECK(t.text(2, 1) == "x3");
  CHECK(t.text(0, 1) == "");  // a number has none
  CHECK(t.text(1, 0) == "");  // nor an empty cell
  CHECK(t.texts.size() == 3);
  const CsvTable trailing = parse_csv("a,b\n1,\n", "e.csv");  // an empty last cell still counts
  REQUIRE(trailing.rows.size() == 1);
  CHECK(std::isnan(trailing.rows[0][1]));
}

TEST_CASE(
    "csv table: a ragged row, a duplicate column or no header is a user error with file:line") {
  CHECK(test::error_of([] { parse_csv("a,b\n1,2\n1,2,3\n", "r.csv"); }) ==
        "r.csv:3: row has 3 cells but the header has 2 columns");
  CHECK_THAT(test::error_of([] { parse_csv("a,b,a\n", "d.csv"); }),
             Catch::StartsWith("d.csv:1: header: duplicate column 'a'"));
  CHECK_THAT(test::error_of([] { parse_csv("\n# only a comment\n", "e.csv"); }),
             Catch::Contains("e.csv: empty CSV file: expected a header row"));
}

TEST_CASE("csv table: read_csv names a missing file") {
  CHECK_THAT(test::error_of([] { read_csv("/nonexistent/squama/history.csv"); }),
             Catch::Contains("/nonexistent/squama/history.csv"));
}
