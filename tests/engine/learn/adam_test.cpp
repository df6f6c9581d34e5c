#include <catch2/catch.hpp>

#include <cmath>

#include "engine/learn/adam.h"

using namespace squama;

TEST_CASE("adam: two steps match a hand computation") {
  AdamState s = make_adam(2);
  Eigen::VectorXd p(2), g(2);
  p << 1.0, -2.0;
  g << 0.5, -4.0;
  const double lr = 0.1, eps = 1e-5;
  adam_step(s, AdamSettings{}, lr, g, p);
  // Step 1: mhat = g, vhat = g^2, so the step is lr * g / (|g| + eps).
  CHECK(p[0] == Approx(1.0 - lr * 0.5 / (0.5 + eps)).epsilon(1e-14));
  CHECK(p[1] == Approx(-2.0 + lr * 4.0 / (4.0 + eps)).epsilon(1e-14));
  // Step 2 with gradient 1 on the first coordinate, by hand.
  Eigen::VectorXd g2(2);
  g2 << 1.0, 0.0;
  const double p0 = p[0];
  adam_step(s, AdamSettings{}, lr, g2, p);
  const double m = 0.9 * 0.1 * 0.5 + 0.1 * 1.0;         // 0.145
  const double v = 0.999 * 0.001 * 0.25 + 0.001 * 1.0;  // 0.00124975
  const double mhat = m / (1 - 0.81), vhat = v / (1 - 0.999 * 0.999);
  CHECK(p[0] == Approx(p0 - lr * mhat / (std::sqrt(vhat) + eps)).epsilon(1e-12));
  CHECK(s.t == 2);
}
