// Paths and helpers shared by the tests: the source tree (projects/, scales/,
// tests/data/) and the built executable.
#pragma once

#include <filesystem>
#include <string>

#include "engine/util/user_error.h"

namespace squama::test {

std::filesystem::path source_dir();
std::filesystem::path project_path(const std::string& name);  // projects/<name>
std::filesystem::path data_path(const std::string& rel);      // tests/data/<rel>
std::filesystem::path squama_binary();
std::filesystem::path temp_dir(const std::string& name);   // fresh, empty, this process's own
std::string scales_dir();                                  // scales/ of the source tree
std::string shell_arg(const std::filesystem::path& path);  // one shell word, single-quoted

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr, interleaved
};
// Runs a shell command line (quoted by the caller), capturing stdout and stderr.
CommandResult run_command(const std::string& command);
// Runs the built `squama` with the given arguments (shell-quoted by the caller).
CommandResult run_squama(const std::string& args);

// The message of the UserError that f() throws ("" when it throws none).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace squama::test
