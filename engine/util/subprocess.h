// Runs a shell command line as a child process with a bounded conversation:
// `input` on its stdin (then closed), at most `max_output` bytes of stdout
// kept, killed (its whole process group) after `timeout_s` seconds. stderr
// is kept too (at most max_output bytes) for error messages. The child runs
// in `cwd` (when not empty) with the parent's environment. With
// `die_with_parent` the child is killed (SIGKILL) when the calling thread
// exits, the parent killed included: no orphan outlives a killed caller.
#pragma once

#include <string>

namespace squama {

struct SubprocessResult {
  int exit_code = -1;  // -1 when killed or not started
  int signal = 0;      // the signal that ended it (0: none)
  bool timed_out = false;
  bool output_truncated = false;
  std::string out, err;
  std::string error;  // a failure to start (fork, pipe, chdir)
};

// `s` as one word for /bin/sh: in single quotes, each ' written as '\''.
std::string shell_quoted(const std::string& s);

SubprocessResult run_subprocess(const std::string& command_line, const std::string& input,
                                double timeout_s, size_t max_output = 1 << 20,
                                const std::string& cwd = "", bool die_with_parent = false);

}  // namespace squama
