// A file watched for changes by its modification time and size: what the
// run monitor polls to re-read outputs of a run that is still going.
#pragma once

#include <cstdint>
#include <filesystem>

namespace squama {

class WatchedFile {
 public:
  WatchedFile() = default;
  explicit WatchedFile(std::filesystem::path file) : file_(std::move(file)) {}

  const std::filesystem::path& path() const { return file_; }
  bool exists() const { return exists_; }
  // True when the file appeared, vanished, or its mtime or size differ from
  // the previous call (the first call reports an existing file as changed).
  bool changed();

 private:
  std::filesystem::path file_;
  bool checked_ = false;
  bool exists_ = false;
  std::filesystem::file_time_type mtime_{};
  std::uintmax_t size_ = 0;
};

}  // namespace squama
