// Closed-loop policies are checked against the robot before they go into a bundle.
#include "engine/deploy/policy_file.h"

#include <catch2/catch.hpp>

#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;

namespace {
std::string tiny() { return test::data_path("deploy/policy_tiny.json").string(); }
std::string edited(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read_file(tiny());
  size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  auto path = test::temp_dir("policy_file") / name;
  write_file_atomic(path, text);
  return path.string();
}
}  // namespace

TEST_CASE("policy file: a consistent policy is accepted with its layer sizes") {
  PolicyFile p = read_policy_file(tiny(), 14, 3);
  CHECK(p.summary["layer_sizes"] == nlohmann::json::array({14, 2, 3}));
  CHECK(p.summary["activations"] == nlohmann::json::array({"tanh", "linear"}));
  CHECK(p.content == read_file(tiny()));
}

TEST_CASE("policy file: size mismatches, bad tags and bad values name the field") {
  CHECK_THROWS_WITH(read_policy_file(tiny(), 16, 3), Catch::Contains("layers[0].weights: rows have 14 inputs; this project's observation has 16 entries"));
  CHECK_THROWS_WITH(read_policy_file(tiny(), 14, 4), Catch::Contains("the robot has 4 joints"));
  CHECK_THROWS_WITH(read_policy_file(edited("fmt.json", "squama-policy-1", "ppo"), 14, 3),
                    Catch::Contains("format: expected \"squama-policy-1\""));
  CHECK_THROWS_WITH(read_policy_file(edited("act.json", "\"linear\"", "\"relu\""), 14, 3),
                    Catch::Contains("layers[1].activation: expected \"linear\""));
  CHECK_THROWS_WITH(read_policy_file(edited("row.json", "[0.5, -0.5]]", "[0.5]]"), 14, 3),
                    Catch::Contains("layers[1].weights[2]: expected an array of 2, found an array of 1"));
  CHECK_THROWS_WITH(read_policy_file(edited("var.json", "1, 4, 1, 1]", "1, -4, 1, 1]"), 14, 3),
                    Catch::Contains("observation.var[11]: expected a finite number >= 0, found -4"));
}
