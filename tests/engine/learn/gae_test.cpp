#include <catch2/catch.hpp>

#include "engine/learn/gae.h"

using namespace squama;

TEST_CASE("gae: a hand-worked three-step trajectory with an episode end") {
  // Steps 0,1 end an episode at step 1; step 2 continues into last_value.
  const double r[3] = {1.0, 2.0, 0.5}, v[3] = {0.5, 1.0, 0.2};
  const unsigned char done[3] = {0, 1, 0};
  const double gamma = 0.9, lambda = 0.8, last = 2.0;
  double adv[3], ret[3];
  compute_gae(3, r, v, done, last, gamma, lambda, adv, ret);
  const double d2 = 0.5 + 0.9 * 2.0 - 0.2;  // 2.1
  const double d1 = 2.0 - 1.0;              // 1.0, no bootstrap through the end
  const double d0 = 1.0 + 0.9 * 1.0 - 0.5;  // 1.4
  CHECK(adv[2] == Approx(d2));
  CHECK(adv[1] == Approx(d1));
  CHECK(adv[0] == Approx(d0 + 0.9 * 0.8 * d1));
  CHECK(ret[0] == Approx(adv[0] + 0.5));
  CHECK(ret[2] == Approx(2.3));
}
