#include "engine/util/subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace squama {

namespace {

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

SubprocessResult run_subprocess(const std::string& command_line, const std::string& input,
                                double timeout_s, size_t max_output, const std::string& cwd,
                                bool die_with_parent) {
  SubprocessResult r;
  int in[2], out[2], err[2];
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0) {
    r.error = std::string("pipe: ") + std::strerror(errno);
    return r;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    r.error = std::string("fork: ") + std::strerror(errno);
    return r;
  }
  if (pid == 0) {  // child: its own process group, so a timeout kills its children too
    ::setpgid(0, 0);
    if (die_with_parent) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) _exit(127);  // the parent already died
    }
    ::dup2(in[0], 0);
    ::dup2(out[1], 1);
    ::dup2(err[1], 2);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) _exit(127);
    ::execl("/bin/sh", "sh", "-c", command_line.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ::setpgid(pid, pid);
  ::close(in[0]);
  ::close(out[1]);
  ::close(err[1]);
  int to_child = in[1], from_out = out[0], from_err = err[0];
  ::fcntl(to_child, F_SETFL, O_NONBLOCK);
  // A child that stops reading must not kill us with SIGPIPE.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  size_t written = 0;
  if (input.empty()) close_fd(to_child);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char buf[65536];
  while (from_out >= 0 || from_err >= 0) {
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      r.timed_out = true;
      break;
    }
    pollfd fds[3];
    int n = 0;
    int which[3];
    if (to_child >= 0) fds[n] = {to_child, POLLOUT, 0}, which[n++] = 0;
    if (from_out >= 0) fds[n] = {from_out, POLLIN, 0}, which[n++] = 1;
    if (from_err >= 0) fds[n] = {from_err, POLLIN, 0}, which[n++] = 2;
    const int ready = ::poll(fds, static_cast<nfds_t>(n), static_cast<int>(left * 1000.0) + 1);
    if (ready < 0 && errno != EINTR) break;
    for (int k = 0; k < n && ready > 0; ++k) {
      if (fds[k].revents == 0) continue;
      if (which[k] == 0) {
        const ssize_t w = ::write(to_child, input.data() + written, input.size() - written);
        if (w > 0) written += static_cast<size_t>(w);
        if (w < 0 && errno != EAGAIN) close_fd(to_child);
        if (written >= input.size()) close_fd(to_child);
        continue;
      }
      int& fd = which[k] == 1 ? from_out : from_err;
      std::string& sink = which[k] == 1 ? r.out : r.err;
      const ssize_t got = ::read(fd, buf, sizeof buf);
      if (got <= 0) {
        if (got == 0 || errno != EAGAIN) close_fd(fd);
        continue;
      }
      const size_t keep =
          std::min(static_cast<size_t>(got), max_output - std::min(max_output, sink.size()));
      sink.append(buf, keep);
      if (keep < static_cast<size_t>(got) && which[k] == 1) r.output_truncated = true;
    }
  }
  close_fd(to_child);
  close_fd(from_out);
  close_fd(from_err);
  int status = 0;
  if (r.timed_out) ::kill(-pid, SIGKILL);
  for (;;) {  // a child may close its pipes and go on running: it still has the deadline
    const pid_t done = ::waitpid(pid, &status, r.timed_out ? 0 : WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) break;
    if (r.timed_out || std::chrono::steady_clock::now() >= deadline) {
      r.timed_out = true;
      ::kill(-pid, SIGKILL);
      continue;
    }
    ::usleep(5000);
  }
  ::kill(-pid, SIGKILL);  // anything it left running in its group
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace squama
