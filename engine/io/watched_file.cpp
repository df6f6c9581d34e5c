#include "engine/io/watched_file.h"

namespace squama {

namespace fs = std::filesystem;

bool WatchedFile::changed() {
  std::error_code ec;
  const bool exists = fs::is_regular_file(file_, ec);
  fs::file_time_type mtime{};
  std::uintmax_t size = 0;
  if (exists) {
    mtime = fs::last_write_time(file_, ec);
    size = fs::file_size(file_, ec);
  }
  const bool first = !checked_;
  const bool differs = exists != exists_ || mtime != mtime_ || size != size_;
  checked_ = true;
  exists_ = exists;
  mtime_ = mtime;
  size_ = size;
  return first ? exists : differs;
}

}  // namespace squama
