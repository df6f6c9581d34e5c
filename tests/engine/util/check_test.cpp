#include "engine/util/check.h"

#include <catch2/catch.hpp>

using namespace squama;

TEST_CASE("check: a failed invariant throws InternalError naming where, why and the expression") {
  const int slots = 0;
  try {
    SQUAMA_ASSERT(slots > 0, "a plate needs a slot");
    FAIL("SQUAMA_ASSERT let a false condition through");
  } catch (const InternalError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::StartsWith("internal error at "));
    CHECK_THAT(msg, Catch::Contains("check_test.cpp:"));
    CHECK_THAT(msg, Catch::EndsWith(": a plate needs a slot (slots > 0)"));
  }
  CHECK_NOTHROW([&] { SQUAMA_ASSERT(slots == 0, "unused"); }());
}

TEST_CASE("check: an internal error is not a user error (the CLI maps them to exit 1 and 2)") {
  bool caught_as_user_error = false;
  try {
    SQUAMA_ASSERT(false, "bug");
  } catch (const std::runtime_error&) {
    caught_as_user_error = true;  // UserError derives from runtime_error
  } catch (const std::logic_error&) {
  }
  CHECK_FALSE(caught_as_user_error);
}
