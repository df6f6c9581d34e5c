#include "test_paths.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>

#include "engine/util/subprocess.h"

namespace squama::test {

namespace fs = std::filesystem;

fs::path source_dir() {
  return SQUAMA_SOURCE_DIR;
}
fs::path project_path(const std::string& name) {
  return source_dir() / "projects" / name;
}
fs::path data_path(const std::string& rel) {
  return source_dir() / "tests" / "data" / rel;
}
fs::path squama_binary() {
  return SQUAMA_BINARY;
}
std::string scales_dir() {
  return (source_dir() / "scales").string();
}

fs::path temp_dir(const std::string& name) {
  // One per process: ctest runs the test cases of one file (which share
  // fixture names) in parallel processes.
  fs::path p = fs::temp_directory_path() / ("squama_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

CommandResult run_squama(const std::string& args) {
  return run_command("'" + squama_binary().string() + "' " + args);
}

CommandResult run_command(const std::string& command) {
  std::string cmd = command + " 2>&1";
  CommandResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string shell_arg(const std::filesystem::path& path) {
  return shell_quoted(path.string());
}

}  // namespace squama::test
