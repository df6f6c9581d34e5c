// Atomic file output: content goes to a temporary file in the same directory,
// is flushed, then renamed over the target, so a reader never sees half a file.
#pragma once

#include <filesystem>
#include <string>

namespace squama {

// Writes `content` to `path` atomically, creating parent directories.
// Throws UserError naming the path when the directory is not writable.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// Reads a whole file; throws UserError naming the path when it is missing or unreadable.
std::string read_file(const std::filesystem::path& path);

}  // namespace squama
