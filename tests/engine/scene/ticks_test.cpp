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
  CHECK(tick_label(-2, 1) == "-2");
}

TEST_CASE("ticks: control-step axes read in thousands and millions, one style along the axis") {
  CHECK(tick_label(0, 20000) == "0");
  CHECK(tick_label(20000, 20000) == "20k");
  CHECK(tick_label(100000, 20000) == "100k");
  CHECK(tick_label(120000, 20000) == "120k");
  CHECK(tick_label(2500, 500) == "2500");  // steps under a thousand stay plain
  CHECK(tick_label(1500000, 500000) == "1.5M");
  CHECK(tick_label(500000, 500000) == "0.5M");
  CHECK(tick_label(10000000, 2000000) == "10M");
  CHECK(tick_label(2000, 1000) == "2k");
}
