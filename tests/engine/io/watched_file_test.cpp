#include "engine/io/watched_file.h"

#include <catch2/catch.hpp>

#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;

TEST_CASE(
    "watched file: it reports appearing, growing and vanishing once each, and nothing between") {
  const auto file = test::temp_dir("watched_file") / "history.csv";
  WatchedFile w(file);
  CHECK_FALSE(w.changed());  // absent from the start: nothing to report
  CHECK_FALSE(w.exists());
  write_file_atomic(file, "a,b\n");
  CHECK(w.changed());
  CHECK(w.exists());
  CHECK_FALSE(w.changed());
  write_file_atomic(file, "a,b\n1,2\n");  // a new size, whatever the clock's resolution
  CHECK(w.changed());
  CHECK_FALSE(w.changed());
  std::filesystem::remove(file);
  CHECK(w.changed());
  CHECK_FALSE(w.exists());
  CHECK_FALSE(w.changed());
}

TEST_CASE("watched file: an existing file is reported on the first call") {
  const auto file = test::temp_dir("watched_existing") / "run.json";
  write_file_atomic(file, "{}");
  WatchedFile w(file);
  CHECK(w.path() == file);
  CHECK(w.changed());
  CHECK_FALSE(w.changed());
}
