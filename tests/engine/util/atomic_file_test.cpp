// util/atomic_file: outputs are whole or absent, never replace what is not a
// regular file, and inputs are read only from bounded regular files.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

TEST_CASE("atomic file: a write creates the folders, replaces a regular file whole and leaves no temporary behind") {
  const fs::path dir = test::temp_dir("atomic_file");
  const fs::path file = dir / "a" / "b" / "out.json";
  write_file_atomic(file, "first");
  CHECK(read_file(file) == "first");
  write_file_atomic(file, std::string(100000, 'x'));
  CHECK(read_file(file) == std::string(100000, 'x'));
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(file.parent_path())) entries += e.is_regular_file();
  CHECK(entries == 1);  // only out.json: the temporary was renamed over it
}

TEST_CASE("atomic file: devices, folders, pipes, links and empty paths are refused and left as they were") {
  const fs::path dir = test::temp_dir("atomic_file_refused");
  CHECK_THROWS_AS(write_file_atomic("", "x"), UserError);
  CHECK_THROWS_WITH(write_file_atomic("/dev/null", "x"), Catch::Contains("/dev/null"));
  CHECK(fs::is_character_file("/dev/null"));  // still the device
  CHECK_THROWS_WITH(write_file_atomic(dir, "x"), Catch::Contains(dir.string()));
  CHECK(fs::is_directory(dir));
  const fs::path pipe = dir / "pipe";
  REQUIRE(mkfifo(pipe.c_str(), 0600) == 0);
  CHECK_THROWS_AS(write_file_atomic(pipe, "x"), UserError);
  CHECK(fs::is_fifo(pipe));
  const fs::path target = dir / "target.txt", link = dir / "link.txt";
  std::ofstream(target) << "kept";
  fs::create_symlink(target, link);
  CHECK_THROWS_AS(write_file_atomic(link, "x"), UserError);
  CHECK(read_file(target) == "kept");
  CHECK_NOTHROW(check_output_file(dir / "new.txt"));  // absent: fine
}

TEST_CASE("atomic file: reading needs a regular file and names the path otherwise") {
  const fs::path dir = test::temp_dir("atomic_file_read");
  CHECK_THROWS_WITH(read_file(dir / "missing.txt"), Catch::Contains("missing.txt"));
  CHECK_THROWS_WITH(read_file("/dev/zero"), Catch::Contains("/dev/zero"));
  CHECK_THROWS_WITH(read_file(dir), Catch::Contains(dir.string()));
}
