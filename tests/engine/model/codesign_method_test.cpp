#include "engine/model/codesign_method.h"

#include <catch2/catch.hpp>

#include <set>

#include "test_paths.h"

using namespace squama;

TEST_CASE("codesign method: one entry per method, unique names, each found by its own name") {
  std::set<std::string> names;
  for (const CodesignMethodInfo& m : codesign_methods()) {
    CHECK(names.insert(m.name).second);
    CHECK(&codesign_method(m.name, "--method") == &m);
    CHECK(std::string(m.help) != "");
  }
  CHECK(names.size() == 8);
  CHECK(codesign_method_names() ==
        "trust_region, bo_shared, random_shared, command, bo_rl, random_rl, fixed_rl, bodygen_mlp");
}

TEST_CASE(
    "codesign method: shared controllers and proposers are as the paper's methods define them") {
  CHECK(codesign_method("trust_region", "").shared);
  CHECK(std::string(codesign_method("trust_region", "").proposer) == "trust_region");
  CHECK_FALSE(codesign_method("bo_rl", "").shared);  // a controller per design, from scratch
  CHECK_FALSE(codesign_method("random_rl", "").shared);
  CHECK(std::string(codesign_method("bo_rl", "").proposer) == "bo");
  CHECK(std::string(codesign_method("command", "").proposer) == "command");
  CHECK(std::string(codesign_method("fixed_rl", "").proposer) == "");
  CHECK(codesign_method("fixed", "").method == CodesignMethod::fixed_rl);  // the short alias
}

TEST_CASE("codesign method: bo and random are ambiguous, an unknown name lists the methods") {
  CHECK_THAT(test::error_of([] { codesign_method("bo", "--method"); }),
             Catch::StartsWith("--method: 'bo' is ambiguous in co-design: bo_rl"));
  CHECK_THAT(
      test::error_of([] { codesign_method("evolution", "p.toml:40: method"); }),
      Catch::StartsWith(
          "p.toml:40: method: unknown co-design method 'evolution' (methods: trust_region,"));
}
