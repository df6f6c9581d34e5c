// The friction element (paper Alg. 1, maximal dissipation over the 8-point
// profile) seen through the simulator: contact forces of a sliding link.
// (force_elements.h includes Simbody, which stays private to engine/sim.)

#include <catch2/catch.hpp>

#include <cmath>

#include "engine/model/chain_robot.h"
#include "engine/sim/sim_model.h"
#include "engine/sim/simulator.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

// One free link sliding at `speed` toward `direction` [rad] (world), scales at `orientation`.
Vec2 friction_on_sliding_link(const std::string& scale, double direction, double orientation,
                              double speed = 0.5) {
  ChainSpec spec;
  spec.links = 1;
  spec.scale = scale;
  spec.mass = 0.2;
  Project p = make_chain_robot(spec);
  p.initial.all.velocity = speed * Vec2{std::cos(direction), std::sin(direction)};
  const SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  sim.reset({orientation});
  std::vector<Vec2> f;
  sim.contact_forces(f);
  REQUIRE(f.size() == 2);
  return f[0] + f[1];
}

}  // namespace

TEST_CASE(
    "force elements: along a profile direction an isotropic link feels mu m g against its "
    "velocity") {
  const double mg = 0.2 * 9.81;
  for (int k = 0; k < 8; ++k) {
    const double dir = k * kPi / 4;
    const Vec2 f = friction_on_sliding_link("iso_1.0", dir, 0.0);
    // |v| = 0.5 m/s >> eps = 0.01 m/s: the regularized magnitude is within 0.05% of Coulomb's.
    CHECK(norm(f) == Approx(mg).epsilon(5e-4));
    CHECK(dot(f, {std::cos(dir), std::sin(dir)}) / norm(f) == Approx(-1.0).epsilon(1e-9));
    CHECK(norm(friction_on_sliding_link("iso_0.2", dir, 0.0)) == Approx(0.2 * mg).epsilon(5e-4));
  }
}

TEST_CASE(
    "force elements: between profile directions it dissipates the 8-gon's support, up to 8% more") {
  // F is cut by eight half-planes at distance mu: an octagon, not a disc. Maximal
  // dissipation picks its vertex, mu / cos(22.5 deg) away, 22.5 deg off -v at worst.
  const double mg = 0.2 * 9.81, half = kPi / 8;
  for (int k = 1; k < 16; ++k) {
    const double dir = k * kPi / 32;
    const double from_profile = std::abs(std::remainder(dir, kPi / 4));
    const Vec2 f = friction_on_sliding_link("iso_1.0", dir, 0.0);
    const double dissipation = -dot(f, {std::cos(dir), std::sin(dir)});
    CHECK(dissipation == Approx(mg * std::cos(half - from_profile) / std::cos(half)).epsilon(2e-3));
    CHECK(norm(f) <= mg / std::cos(half) * (1 + 1e-3));
  }
}

TEST_CASE(
    "force elements: a directional scale resists sliding against its axis more than along it") {
  const double along =
      norm(friction_on_sliding_link("rearward", 0.0, 0.0));  // forward: mu 0.2 at 0 deg
  const double against = norm(friction_on_sliding_link("rearward", kPi, 0.0));
  CHECK(along == Approx(0.2 * 0.2 * 9.81).epsilon(0.02));
  CHECK(against == Approx(1.0 * 0.2 * 9.81).epsilon(0.02));
  // Turning the scales by the design angle turns the low-friction direction with them.
  const double turned = norm(friction_on_sliding_link("rearward", kPi / 2, kPi / 2));
  CHECK(turned == Approx(along).epsilon(1e-6));
}

TEST_CASE(
    "force elements: a link at rest feels no friction, slow sliding is regularized, not Coulomb") {
  CHECK(norm(friction_on_sliding_link("iso_1.0", 0.0, 0.0, 0.0)) == 0.0);
  const double slow = norm(friction_on_sliding_link("iso_1.0", 0.0, 0.0, 0.001));  // 0.1 eps
  CHECK(slow > 0.0);
  CHECK(slow < 0.5 * 0.2 * 9.81);
}
