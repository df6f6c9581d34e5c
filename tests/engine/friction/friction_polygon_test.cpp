#include "engine/friction/friction_polygon.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "engine/friction/friction_law.h"
#include "engine/util/angles.h"

using namespace squama;

namespace {

// Brute force, independent of the vertex construction: sweep rays from the
// origin, find where each leaves F (the nearest half-plane), keep the boundary
// point minimizing v.f.
Vec2 brute_force_support(const FrictionProfile& mu, Vec2 v, int samples = 400000) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 arg;
  for (int i = 0; i < samples; ++i) {
    double a = 2.0 * kPi * i / samples;
    Vec2 e{std::cos(a), std::sin(a)};
    double r = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kProfilePoints; ++k) {
      double c = dot(-profile_direction(k), e);
      if (c > 0) r = std::min(r, mu[k] / c);
    }
    Vec2 p = r * e;
    double s = dot(v, p);
    if (s < best) {
      best = s;
      arg = p;
    }
  }
  return arg;
}

FrictionProfile random_profile(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 1.5);
  FrictionProfile mu;
  for (double& m : mu) m = u(rng);
  return mu;
}

FrictionProfile constant(double m) {
  FrictionProfile mu;
  mu.fill(m);
  return mu;
}

const FrictionProfile kDirectional{0.2, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};

}  // namespace

TEST_CASE("friction: exact support equals the brute-force minimum over the polygon") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(0, 2 * kPi);
  for (int trial = 0; trial < 40; ++trial) {
    FrictionProfile mu = random_profile(rng);
    FrictionPolygon poly = make_friction_polygon(mu);
    Vec2 v = rotate({1.0, 0.0}, ang(rng));
    Vec2 f = support_exact(poly, v);
    Vec2 g = brute_force_support(mu, v);
    INFO("trial " << trial);
    // The sweep resolution bounds how close the sampled boundary gets.
    CHECK(dot(v, f) == Approx(dot(v, g)).margin(5e-5));
    CHECK(dot(v, f) <= dot(v, g) + 1e-12);
    CHECK(norm(f - g) < 1e-3);
    // f lies in F (every constraint holds).
    for (int k = 0; k < kProfilePoints; ++k) CHECK(-dot(f, profile_direction(k)) <= mu[k] + 1e-12);
  }
}

TEST_CASE("friction: effective profile equals the given one when no constraint is redundant") {
  FrictionPolygon iso = make_friction_polygon(constant(0.8));
  CHECK(iso.count == 8);
  for (double e : effective_profile(iso)) CHECK(e == Approx(0.8).epsilon(1e-12));
  FrictionProfile mild{1.0, 0.9, 1.0, 0.9, 1.0, 0.9, 1.0, 0.9};
  FrictionProfile eff = effective_profile(make_friction_polygon(mild));
  for (int k = 0; k < kProfilePoints; ++k) CHECK(eff[k] == Approx(mild[k]).epsilon(1e-12));
}

TEST_CASE("friction: a redundant constraint gives an effective coefficient below the given one") {
  FrictionPolygon poly = make_friction_polygon(kDirectional);
  FrictionProfile eff = effective_profile(poly);
  CHECK(eff[0] == Approx(0.2));
  // 45 deg: f_x >= -0.2 and f_y >= -1 bound -(f_x + f_y)/sqrt2 by 1.2/sqrt2.
  CHECK(eff[1] == Approx(1.2 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(eff[7] == Approx(1.2 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(eff[1] < kDirectional[1] - 0.1);
  for (int k : {2, 3, 4, 5, 6}) CHECK(eff[k] == Approx(1.0));
  CHECK(poly.count == 6);
}

TEST_CASE("friction: a low coefficient between high ones stays low (not the convex hull)") {
  FrictionPolygon poly = make_friction_polygon(kDirectional);
  FrictionLaw law{0.0, 0.0};
  Vec2 f = friction_force(poly, law, {1.0, 0.0}, 1.0, 0.0, 10.0);
  CHECK(f.x == Approx(-2.0));  // mu_0 * fn
  CHECK(f.y == Approx(0.0).margin(1e-12));
  Vec2 back = friction_force(poly, law, {-1.0, 0.0}, 1.0, 0.0, 10.0);
  CHECK(back.x == Approx(10.0));
}

TEST_CASE("friction: the force dissipates energy for every profile and velocity") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ang(0, 2 * kPi), spd(0.0, 3.0);
  for (int trial = 0; trial < 2000; ++trial) {
    FrictionPolygon poly = make_friction_polygon(random_profile(rng));
    Vec2 v = spd(rng) * rotate({1.0, 0.0}, ang(rng));
    double a = ang(rng), c = std::cos(a), s = std::sin(a);
    for (double t : {0.0, 0.5 * max_dissipative_temperature(poly), max_dissipative_temperature(poly)}) {
      FrictionLaw law{0.01, t};
      Vec2 f = friction_force(poly, law, v, c, s, 2.0);
      CHECK(-dot(v, f) >= 0.0);
    }
  }
}

TEST_CASE("friction: the smoothed force converges to the exact one as temperature goes to 0") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(0, 2 * kPi);
  for (int trial = 0; trial < 50; ++trial) {
    FrictionPolygon poly = make_friction_polygon(random_profile(rng));
    Vec2 v = rotate({1.0, 0.0}, ang(rng));
    Vec2 exact = support_exact(poly, v);
    double prev = std::numeric_limits<double>::infinity();
    for (double t : {1e-1, 1e-2, 1e-3, 1e-4}) {
      double err = norm(support_smoothed(poly, v, t) - exact);
      CHECK(err <= prev + 1e-15);
      prev = err;
    }
    // A random direction is almost never a tie: the smallest temperature is exact.
    CHECK(prev < 1e-6);
  }
}

TEST_CASE("friction: rotating the profile by d rotates the force by d") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ang(0, 2 * kPi);
  FrictionLaw law{0.01, 0.0};
  for (int trial = 0; trial < 200; ++trial) {
    FrictionPolygon poly = make_friction_polygon(random_profile(rng));
    double d = ang(rng);
    Vec2 v = 0.7 * rotate({1.0, 0.0}, ang(rng));
    Vec2 f0 = friction_force(poly, law, v, 1.0, 0.0, 3.0);
    Vec2 fd = friction_force(poly, law, rotate(v, d), std::cos(d), std::sin(d), 3.0);
    Vec2 expect = rotate(f0, d);
    CHECK(fd.x == Approx(expect.x).margin(1e-9));
    CHECK(fd.y == Approx(expect.y).margin(1e-9));
  }
  // A 45-degree rotation equals shifting the radar chart by one point.
  FrictionProfile mu = random_profile(rng), shifted;
  for (int k = 0; k < kProfilePoints; ++k) shifted[(k + 1) % kProfilePoints] = mu[k];
  FrictionPolygon a = make_friction_polygon(mu), b = make_friction_polygon(shifted);
  double c = std::cos(kPi / 4), s = std::sin(kPi / 4);
  for (int trial = 0; trial < 50; ++trial) {
    Vec2 v = rotate({1.0, 0.0}, ang(rng));
    Vec2 fa = friction_force(a, law, v, c, s, 1.0);
    Vec2 fb = friction_force(b, law, v, 1.0, 0.0, 1.0);
    CHECK(norm(fa - fb) < 1e-9);
  }
}

TEST_CASE("friction: sliding along an edge normal gives the force opposite the velocity") {
  FrictionPolygon poly = make_friction_polygon(kDirectional);
  Vec2 f = support_exact(poly, {1.0, 0.0});
  CHECK(f.x == Approx(-0.2));
  CHECK(f.y == Approx(0.0).margin(1e-12));
  // Sideways the edge f_y = -1 is not symmetric about the y axis; the point
  // opposite v is still on it.
  Vec2 side = support_exact(poly, {0.0, 1.0});
  CHECK(side.x == Approx(0.0).margin(1e-12));
  CHECK(side.y == Approx(-1.0));
}

TEST_CASE("friction: a point mass sliding along u_k stops after v0^2/(2 mu_k g)") {
  const double g = 9.81, m = 1.0, dt = 1e-4, v0 = 1.0;
  FrictionPolygon poly = make_friction_polygon(kDirectional);
  FrictionLaw law{0.01, 0.0};
  for (int k : {0, 2, 4}) {
    Vec2 u = profile_direction(k);
    Vec2 x{0, 0}, v = v0 * u;
    for (int step = 0; step < 200000 && norm(v) > 1e-4; ++step) {
      Vec2 f = friction_force(poly, law, v, 1.0, 0.0, m * g);
      v = v + (dt / m) * f;
      x = x + dt * v;
    }
    double expect = v0 * v0 / (2.0 * kDirectional[k] * g);
    INFO("direction " << k);
    CHECK(dot(x, u) == Approx(expect).epsilon(0.01));
    CHECK(std::abs(cross(u, x)) < 1e-9);
  }
}

TEST_CASE("friction: the speed regularization vanishes at rest and saturates when sliding") {
  CHECK(speed_factor(0.0, 0.01) == 0.0);
  CHECK(speed_factor(0.01, 0.01) == Approx(1.0 / std::sqrt(2.0)));
  CHECK(speed_factor(1.0, 0.01) > 0.9999);
}
