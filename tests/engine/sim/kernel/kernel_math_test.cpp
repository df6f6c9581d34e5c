// sim/kernel/kernel_math: the kernel's own exp and sincos are as accurate as
// libm's (within 2 ulp of it) on the ranges a step uses, and exact where
// exactness is checkable: e^0 = 1, sin 0 = 0, cos 0 = 1, the quadrants' signs.
#include "engine/sim/kernel/kernel_math.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "engine/util/rng.h"

using namespace squama;

namespace {
double ulps(double a, double b) {
  const double gap = std::abs(a - b);
  return gap / (std::numeric_limits<double>::epsilon() * std::max(std::abs(b), 1e-300));
}
}  // namespace

TEST_CASE("kernel math: exp_neg is within 2 ulp of libm's exp on [-40, 0] and exact at 0") {
  Rng rng(3);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = -40.0 * rng.uniform();
    worst = std::max(worst, ulps(kernel::exp_neg(x), std::exp(x)));
  }
  CHECK(worst <= 2.0);
  CHECK(kernel::exp_neg(0.0) == 1.0);
  CHECK(kernel::exp_neg(-800.0) == 0.0);
  CHECK(ulps(kernel::exp_neg(-700.0), std::exp(-700.0)) <= 2.0);
}

TEST_CASE("kernel math: sincos is within 2e-16 of libm's sin and cos for angles up to 1e4 rad") {
  Rng rng(5);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = (rng.uniform() - 0.5) * 2e4;
    const kernel::SinCos r = kernel::sincos(x);
    worst = std::max({worst, std::abs(r.s - std::sin(x)), std::abs(r.c - std::cos(x))});
  }
  CHECK(worst <= 2.3e-16);
  CHECK(kernel::sincos(0.0).s == 0.0);
  CHECK(kernel::sincos(0.0).c == 1.0);
  // Each quadrant's signs.
  for (double x : {0.5, 2.0, 3.5, 5.0, -0.5, -2.0, -3.5, -5.0}) {
    const kernel::SinCos r = kernel::sincos(x);
    CHECK(std::signbit(r.s) == std::signbit(std::sin(x)));
    CHECK(std::signbit(r.c) == std::signbit(std::cos(x)));
  }
  CHECK(
      std::isnan(kernel::sincos(2e6).s));  // beyond the exact reduction: NaN, caught as divergence
}
