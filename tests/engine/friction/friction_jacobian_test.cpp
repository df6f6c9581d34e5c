#include "engine/friction/friction_jacobian.h"

#include <catch2/catch.hpp>

#include <random>

#include "engine/util/angles.h"

using namespace squama;

TEST_CASE("friction jacobian: the full derivative matches central differences") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> mu(0.1, 1.5), ang(0, 2 * kPi), spd(0.003, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    FrictionProfile p;
    for (double& m : p) m = mu(rng);
    FrictionPolygon poly = make_friction_polygon(p);
    FrictionLaw law{0.01, 0.05};
    double a = ang(rng), c = std::cos(a), s = std::sin(a);
    Vec2 v = spd(rng) * rotate({1.0, 0.0}, ang(rng));
    Mat2 J = friction_force_jacobian(poly, law, v, c, s, 2.0);
    const double h = 1e-7;
    Vec2 dx = (0.5 / h) * (friction_force(poly, law, v + Vec2{h, 0}, c, s, 2.0) -
                           friction_force(poly, law, v - Vec2{h, 0}, c, s, 2.0));
    Vec2 dy = (0.5 / h) * (friction_force(poly, law, v + Vec2{0, h}, c, s, 2.0) -
                           friction_force(poly, law, v - Vec2{0, h}, c, s, 2.0));
    double scale = 1.0 + std::abs(dx.x) + std::abs(dx.y) + std::abs(dy.x) + std::abs(dy.y);
    INFO("trial " << trial);
    CHECK(J.xx == Approx(dx.x).margin(1e-4 * scale));
    CHECK(J.yx == Approx(dx.y).margin(1e-4 * scale));
    CHECK(J.xy == Approx(dy.x).margin(1e-4 * scale));
    CHECK(J.yy == Approx(dy.y).margin(1e-4 * scale));
  }
}

TEST_CASE("friction jacobian: the speed part is the derivative along the velocity") {
  FrictionPolygon poly = make_friction_polygon({0.2, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0});
  FrictionLaw law{0.01, 0.01};
  Vec2 v{0.004, 0.001};
  Mat2 J = friction_force_jacobian(poly, law, v, 1.0, 0.0, 1.0, JacobianPart::speed);
  Mat2 F = friction_force_jacobian(poly, law, v, 1.0, 0.0, 1.0, JacobianPart::full);
  // Along v both agree (the smoothed support is 0-homogeneous in v).
  Vec2 u = (1.0 / norm(v)) * v;
  CHECK(J.xx * u.x + J.xy * u.y == Approx(F.xx * u.x + F.xy * u.y).epsilon(1e-9));
  CHECK(J.yx * u.x + J.yy * u.y == Approx(F.yx * u.x + F.yy * u.y).epsilon(1e-9));
  // Dissipative: -u . (J u) > 0 near rest.
  CHECK(-(u.x * (J.xx * u.x + J.xy * u.y) + u.y * (J.yx * u.x + J.yy * u.y)) > 0);
}
