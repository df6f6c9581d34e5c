#include "engine/util/subprocess.h"

#include <catch2/catch.hpp>

#include <csignal>
#include <string>

#include "test_paths.h"

using namespace squama;

TEST_CASE(
    "subprocess: stdin reaches the child, stdout and stderr come back apart, with the exit code") {
  const SubprocessResult r =
      run_subprocess("tr a-z A-Z; echo oops >&2; exit 3", "design please\n", 10.0);
  CHECK(r.error == "");
  CHECK(r.exit_code == 3);
  CHECK(r.signal == 0);
  CHECK_FALSE(r.timed_out);
  CHECK(r.out == "DESIGN PLEASE\n");
  CHECK(r.err == "oops\n");
}

TEST_CASE("subprocess: a large input is written while the child answers (no pipe deadlock)") {
  const std::string big(3 << 20, 'x');  // larger than any pipe buffer, both ways
  const SubprocessResult r = run_subprocess("cat", big, 30.0, 4 << 20);
  CHECK(r.exit_code == 0);
  CHECK(r.out.size() == big.size());
  CHECK_FALSE(r.output_truncated);
}

TEST_CASE("subprocess: output beyond the limit is cut and flagged") {
  const SubprocessResult r = run_subprocess("head -c 100000 /dev/zero", "", 10.0, 1000);
  CHECK(r.output_truncated);
  CHECK(r.out.size() == 1000);
}

TEST_CASE("subprocess: a child past its timeout is killed with its whole process group") {
  const auto dir = test::temp_dir("subprocess_timeout");
  // The grandchild would write the marker after 1 s if the group survived.
  const SubprocessResult r =
      run_subprocess("(sleep 1; touch '" + (dir / "survived").string() + "') & sleep 30", "", 0.3);
  CHECK(r.timed_out);
  CHECK(r.exit_code == -1);
  const SubprocessResult wait = run_subprocess("sleep 2", "", 10.0);
  REQUIRE(wait.exit_code == 0);
  CHECK_FALSE(std::filesystem::exists(dir / "survived"));
}

TEST_CASE(
    "subprocess: a child ended by a signal reports it, a child ignoring stdin does not break us") {
  const SubprocessResult killed = run_subprocess("kill -SEGV $$", "", 10.0);
  CHECK(killed.signal == SIGSEGV);
  CHECK(killed.exit_code == -1);
  const SubprocessResult deaf = run_subprocess("exit 0", std::string(1 << 20, 'y'), 10.0);
  CHECK(deaf.exit_code == 0);
  CHECK(deaf.error == "");
}

TEST_CASE("subprocess: the child runs in the given directory") {
  const auto dir = test::temp_dir("subprocess_cwd");
  const SubprocessResult r = run_subprocess("pwd -P", "", 10.0, 1 << 20, dir.string());
  CHECK(r.out == std::filesystem::canonical(dir).string() + "\n");
  const SubprocessResult missing =
      run_subprocess("pwd", "", 10.0, 1 << 20, (dir / "nope").string());
  CHECK(missing.exit_code == 127);
}

TEST_CASE("subprocess: shell_quoted passes any text through the shell as one word") {
  for (const std::string s : {"plain", "it's", "$HOME `id` \"x\" \\n", "a b\tc", ""}) {
    const SubprocessResult r = run_subprocess("printf %s " + shell_quoted(s), "", 10.0);
    CHECK(r.out == s);
  }
}
