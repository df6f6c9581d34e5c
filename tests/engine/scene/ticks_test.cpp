// scene/ticks: axis ticks at round steps.
#include <catch2/catch.hpp>

#include "engine/scene/ticks.h"

using namespace squama;
using namespace squama::scene;

TEST_CASE("ticks: round steps that cover the range") {
  CHECK(nice_step(0.3) == Approx(0.5));
  CHECK(nice_step(7) == Approx(10));
  auto t = nice_ticks(0.13, 9.7, 5);
  CHECK(t.front() <= 0.13);
  CHECK(t.back() >= 9.7);
  CHECK(tick_label(0.25, 0.05) == "0.25");
}
