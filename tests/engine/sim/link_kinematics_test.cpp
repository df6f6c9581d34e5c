// sim/link_kinematics: what a state looks like from outside, checked against
// rigid-body formulas on a straight chain thrown with a known velocity: link
// velocities v + w x r, the mass-weighted centre, and the kinetic energy
// sum 1/2 m |v|^2 + 1/2 I w^2 with I = m (L^2 + W^2) / 12.
#include <catch2/catch.hpp>

#include "engine/model/chain_robot.h"
#include "engine/sim/simulator.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("link kinematics: a thrown rigid chain has the velocities, centre and energy of rigid-body motion") {
  ChainSpec spec;
  spec.links = 3;
  Project p = make_chain_robot(spec);
  p.links[1].mass = 0.3;  // an off-centre centre of mass
  p.initial.all.velocity = {0.3, 0.1};  // of the root link's centre
  p.initial.all.angular_velocity = 2.0;
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  std::vector<LinkPose> pose;
  std::vector<Vec2> v;
  std::vector<double> w, heights;
  sim.link_poses(pose);
  sim.link_velocities(v, w);
  sim.link_heights(heights);
  REQUIRE(pose.size() == 3);
  const int root = model.topology().roots[0];
  double mass = 0, energy = 0;
  Vec2 com;
  for (int i = 0; i < 3; ++i) {
    const Vec2 r{pose[i].x - pose[root].x, pose[i].y - pose[root].y};
    CHECK(w[i] == Approx(2.0));
    CHECK(v[i].x == Approx(0.3 - 2.0 * r.y).margin(1e-12));
    CHECK(v[i].y == Approx(0.1 + 2.0 * r.x).margin(1e-12));
    CHECK(heights[i] == 0.0);  // planar mode
    const Link& l = p.links[i];
    energy += 0.5 * l.mass * (v[i].x * v[i].x + v[i].y * v[i].y) +
              0.5 * l.mass * (l.length * l.length + l.width * l.width) / 12.0 * 4.0;
    com = com + l.mass * Vec2{pose[i].x, pose[i].y};
    mass += l.mass;
  }
  com = (1.0 / mass) * com;
  CHECK(sim.kinetic_energy() == Approx(energy).epsilon(1e-12));
  CHECK(sim.center_of_mass().x == Approx(com.x).margin(1e-15));
  CHECK(sim.center_of_mass().y == Approx(com.y).margin(1e-15));
  // Links 0.1 m long in a row along x at rest pose: neighbours 0.1 m apart.
  CHECK(std::abs(pose[1].x - pose[0].x) == Approx(0.1));
  // Friction opposes the motion of every contact point (maximal dissipation):
  // F . v < 0 at each of the 2 Gauss points per link.
  std::vector<Vec2> f;
  sim.contact_forces(f);
  REQUIRE(f.size() == model.contacts().size());
  double power = 0;
  for (size_t c = 0; c < f.size(); ++c) {
    const int i = model.contacts()[c].link;
    const Vec2 local = model.contacts()[c].local;
    const double ct = std::cos(pose[i].theta), st = std::sin(pose[i].theta);
    const Vec2 rw{ct * local.x - st * local.y, st * local.x + ct * local.y};
    const Vec2 vp{v[i].x - w[i] * rw.y, v[i].y + w[i] * rw.x};
    power += f[c].x * vp.x + f[c].y * vp.y;
    CHECK(f[c].x * vp.x + f[c].y * vp.y < 0.0);
  }
  CHECK(power < 0.0);
}
