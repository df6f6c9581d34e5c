// Atomic file output: content goes to a temporary file in the same directory,
// is flushed, then renamed over the target, so a reader never sees half a file.
#pragma once

#include <filesystem>
#include <string>

namespace squama {

// Throws UserError when `path` is empty or names something that exists and is
// not a regular file (a device such as /dev/null, a directory, a pipe, a
// link): outputs never replace those.
void check_output_file(const std::filesystem::path& path);

// Writes `content` to `path` atomically, creating parent directories.
// Throws UserError naming the path when the directory is not writable, or as
// check_output_file.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// Reads a whole regular file of at most 256 MiB; throws UserError naming the
// path when it is missing, unreadable, not a regular file (e.g. /dev/zero) or larger.
std::string read_file(const std::filesystem::path& path);

}  // namespace squama
