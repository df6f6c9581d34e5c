#include "engine/util/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

void check_output_file(const fs::path& path) {
  if (path.empty()) throw UserError("an output path is empty (an unset shell variable?); give a file or directory");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw UserError(path.string() + ": exists and is not a regular file (a device, directory, pipe or link); "
                    "squama writes only regular files and never replaces anything else");
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  check_output_file(path);
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec) throw UserError(path.parent_path().string() + ": cannot create directory: " + ec.message());
  fs::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw UserError(path.string() + ": cannot write: " + std::strerror(errno));
  const char* data = content.data();
  size_t left = content.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw UserError(path.string() + ": write failed: " + std::strerror(err));
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    throw UserError(path.string() + ": cannot replace: " + std::strerror(err));
  }
}

std::string read_file(const fs::path& path) {
  std::error_code ec;
  if (path.empty()) throw UserError("an input path is empty (an unset shell variable?)");
  if (!fs::exists(path, ec)) throw UserError(path.string() + ": no such file");
  if (fs::is_directory(path, ec)) throw UserError(path.string() + ": is a directory, expected a file");
  if (!fs::is_regular_file(path, ec))
    throw UserError(path.string() + ": is not a regular file (a device or pipe); squama reads only regular files");
  constexpr std::uintmax_t kLimit = 256u << 20;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kLimit)
    throw UserError(fmt::format("{}: {} bytes is more than squama reads from one file ({} MiB)", path.string(), size,
                                kLimit >> 20));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path.string() + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace squama
