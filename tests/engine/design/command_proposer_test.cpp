// The external design proposer (method "command", the paper's LLM
// baselines): answers are validated, a broken or hostile program is retried
// a bounded number of times and then stopped with an error that names it,
// and its exchanges stay in the run folder.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>

#include "engine/design/command_proposer.h"
#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

CommandProposerSettings settings(const std::string& command, const std::string& dir, double timeout = 5.0) {
  CommandProposerSettings s;
  s.command = command;
  s.work_dir = (test::temp_dir(dir) / "proposer").string();
  s.timeout_s = timeout;
  s.free_links = {"head", "tail"};
  s.problem = {{"robot", {{"links", {{{"name", "head"}, {"start_orientation_deg", 10.0}},
                                     {{"name", "tail"}, {"start_orientation_deg", 350.0}}}}}}};
  return s;
}

}  // namespace

TEST_CASE("command proposer: answers are checked for count, type, finiteness and range") {
  CHECK(parse_proposer_answer("{\"orientation_deg\": [90, -90]}", 2) ==
        DesignVector{deg_to_rad(90), wrap_two_pi(deg_to_rad(-90))});
  CHECK(parse_proposer_answer("thinking...\n{\"orientation_deg\": [1, 2]}\n", 2).size() == 2);  // chatter first
  CHECK_THROWS_WITH(parse_proposer_answer("{\"orientation_deg\": [1]}", 2), Catch::Contains("has 1 values, expected 2"));
  CHECK_THROWS_WITH(parse_proposer_answer("{\"orientation_deg\": [1, \"NaN\"]}", 2), Catch::Contains("not a number"));
  CHECK_THROWS_WITH(parse_proposer_answer("{\"orientation_deg\": [1, 1e9]}", 2), Catch::Contains("within +-3600"));
  CHECK_THROWS_WITH(parse_proposer_answer("sure, try 30 and 40 degrees", 2), Catch::Contains("no JSON object"));
  CHECK_THROWS_WITH(parse_proposer_answer("{\"design\": [1, 2]}", 2), Catch::Contains("no \"orientation_deg\""));
}

TEST_CASE("command proposer: the shipped example proposer steps around the best design") {
  const std::string script = (test::source_dir() / "scripts/proposers/local_step.py").string();
  CommandProposerSettings s = settings("python3 '" + script + "' --step 20", "proposer_example");
  auto m = make_command_proposer(s);
  Rng rng(1);
  const DesignVector first = m->propose(1, rng).at(0);  // round 0: around the start design
  CHECK(std::abs(wrap_pi(first[0] - deg_to_rad(10))) <= deg_to_rad(20) + 1e-9);
  CHECK(std::abs(wrap_pi(first[1] - deg_to_rad(350))) <= deg_to_rad(20) + 1e-9);
  m->observe({{1.0, 2.0}, first}, {5.0, 1.0});
  const DesignVector second = m->propose(1, rng).at(0);  // around the best told, (1, 2) rad
  CHECK(std::abs(wrap_pi(second[0] - 1.0)) <= deg_to_rad(20) + 1e-9);
  CHECK(std::abs(wrap_pi(second[1] - 2.0)) <= deg_to_rad(20) + 1e-9);
  // The exchange is kept in the work dir, the request with the history.
  const auto log = nlohmann::json::parse(read_file(fs::path(s.work_dir) / "round_2.json"));
  CHECK(log["verdict"] == "ok");
  CHECK(log["request"]["history"].size() == 2);
  CHECK_FALSE(m->replayable());
}

TEST_CASE("command proposer: a broken program is retried, then stopped with an error naming it") {
  Rng rng(1);
  struct Case {
    const char* command;
    const char* message;
  };
  for (const Case& c : {Case{"exit 3", "exit code 3"}, Case{"echo hello", "no JSON object"},
                        Case{"echo '{\"orientation_deg\": [1, 2, 3]}'", "has 3 values, expected 2"},
                        Case{"kill -9 $$", "killed by signal 9"}}) {
    INFO(c.command);
    auto m = make_command_proposer(settings(c.command, "proposer_broken"));
    CHECK_THROWS_WITH(m->propose(1, rng), Catch::Contains(std::string("design proposer '") + c.command) &&
                                              Catch::Contains("no valid design after 3 attempts") &&
                                              Catch::Contains(c.message));
  }
}

TEST_CASE("command proposer: a hanging or flooding program is killed at the timeout") {
  Rng rng(1);
  for (const char* command : {"sleep 30", "yes", "exec 1>&-; sleep 30"}) {
    INFO(command);
    auto m = make_command_proposer(settings(command, "proposer_hang", 0.3));
    const auto t0 = std::chrono::steady_clock::now();
    CHECK_THROWS_WITH(m->propose(1, rng), Catch::Contains("no answer within 0.3 s") ||
                                              Catch::Contains("more than 1 MiB"));
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 5.0);
  }
}

TEST_CASE("command proposer: a program that fails once is asked again") {
  // Fails on the first call (leaves a marker in its working directory), answers on the second.
  auto m = make_command_proposer(settings(
      "if [ -f tried ]; then echo '{\"orientation_deg\": [30, 60]}'; else touch tried; exit 1; fi", "proposer_retry"));
  Rng rng(1);
  CHECK(m->propose(1, rng).at(0) == DesignVector{deg_to_rad(30), deg_to_rad(60)});
}
