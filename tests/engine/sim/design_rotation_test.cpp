// The design angle turns a link's scales counterclockwise from its forward
// axis, on top of the link's heading: checked on the Simbody simulator
// against Coulomb's analytic stopping distance v0^2 / (2 mu g), for design
// angles that are neither 0 nor pi. A sign error in how heading and design
// combine (or a mirrored design) sends the box the wrong way or stops it 5x
// sooner.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

// One 1 kg box with 'directional' scales (mu 0.2 along the scale's principal
// axis, 1.0 elsewhere), link heading `heading_deg`, design `design_deg`,
// pushed at 0.5 m/s toward `push_deg` (world); its displacement after 1 s.
Vec2 slide(double heading_deg, double design_deg, double push_deg) {
  Project p;
  p.name = "box";
  p.source_file = "box.toml";
  Link l;
  l.name = "box";
  l.length = l.width = 0.1;
  l.height = 0.05;
  l.mass = 1.0;
  l.scale = "directional";
  p.links = {l};
  p.design.orientation = {wrap_two_pi(deg_to_rad(design_deg))};
  p.design.frozen = {false};
  p.initial.all.heading = deg_to_rad(heading_deg);
  p.initial.all.velocity = 0.5 * Vec2{std::cos(deg_to_rad(push_deg)), std::sin(deg_to_rad(push_deg))};
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  const OpenLoopRun run = run_open_loop(sim, 1.0, 0.0);
  return run.summary.final_com - run.summary.initial_com;
}

}  // namespace

TEST_CASE("design rotation: scales turned by 37 and 90 deg slide along heading + design, as Coulomb predicts") {
  const double easy = 0.25 / (2 * 0.2 * 9.81);  // v0^2 / (2 mu g) at mu 0.2: 0.0637 m
  const double hard = 0.25 / (2 * 1.0 * 9.81);  // at mu 1.0: 0.0127 m
  struct Case {
    double heading, design;
  };
  for (const Case& c : {Case{0, 90}, Case{0, 37}, Case{30, 37}, Case{-50, 90}}) {
    const double axis = c.heading + c.design;  // the scale's principal axis in the world
    INFO("heading " << c.heading << " deg, design " << c.design << " deg: easy axis at " << axis << " deg");
    const Vec2 along = slide(c.heading, c.design, axis);
    const Vec2 mirrored = slide(c.heading, c.design, c.heading - c.design);  // where a sign error would point it
    CHECK(norm(along) == Approx(easy).epsilon(0.02));  // straight along the symmetry axis, Coulomb's distance
    CHECK(std::abs(wrap_pi(std::atan2(along.y, along.x) - deg_to_rad(axis))) < 1e-4);  // rad: no bend
    CHECK(norm(mirrored) < 0.5 * easy);  // off the easy axis: high friction stops it sooner
    const Vec2 against = slide(c.heading, c.design, axis + 180);
    CHECK(norm(against) == Approx(hard).epsilon(0.02));
  }
}
