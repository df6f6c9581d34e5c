// sim/kernel: the planar kernel is the model Simbody runs in planar mode.
// From the same state, one step of each engine builds the same mass matrix,
// generalized force and implicit system and lands on the same state (to
// rounding); over 10 s of every shipped planar project's gait or of seeded
// random servo commands, the centre of mass and heading agree with Simbody's.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/model/chain_robot.h"
#include "engine/sim/kernel/kernel_model.h"
#include "engine/sim/simulator.h"
#include "engine/task/open_loop_run.h"
#include "engine/util/angles.h"
#include "engine/util/rng.h"
#include "scale_library_fixture.h"

using namespace squama;

namespace {

Project with_engine(Project p, SimEngine engine) {
  p.sim.engine = engine;
  return p;
}

// Every shipped project the kernel can step: planar mode, implicit Euler.
std::vector<std::string> planar_projects() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(test::source_dir() / "projects")) {
    if (e.path().extension() != ".toml") continue;
    const Project p = test::shipped_project(e.path().filename().string());
    if (p.sim.mode == SimMode::planar && p.sim.integrator == Integrator::implicit_euler)
      out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A random state near the project's start: joints within their limits and
// moving, the bodies sliding and turning, setpoints and targets anywhere in
// the limits.
SimSnapshot random_state(const Simulator& sim, const kernel::KernelModel& km, Rng& rng) {
  const SimModel& m = sim.model();
  SimSnapshot s = sim.snapshot();
  auto within = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  for (double& u : s.u) u = within(-0.5, 0.5);  // roots and objects: m/s and rad/s
  for (int j = 0; j < m.joint_count(); ++j) {
    const ServoParams& sp = m.servo(j);
    const int k = km.joint_u[j];
    s.q[k] = within(sp.lower, sp.upper);
    s.u[k] = within(-4.0, 4.0);
    s.setpoint[j] = within(sp.lower, sp.upper);
    s.targets[j] = within(sp.lower, sp.upper);
  }
  return s;
}

double relative_gap(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double scale = std::max(b.cwiseAbs().maxCoeff(), 1e-300);
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

double relative_gap(const std::vector<double>& a, const std::vector<double>& b) {
  double gap = 0.0, scale = 1e-300;
  for (size_t i = 0; i < a.size(); ++i) {
    gap = std::max(gap, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return gap / scale;
}

}  // namespace

TEST_CASE(
    "kernel: the shipped planar projects are all stepped by it (every planar project is covered "
    "below)") {
  const std::vector<std::string> names = planar_projects();
  CHECK(names.size() >= 20);
  for (const std::string& n : names) {
    const Project p = test::shipped_project(n);
    CHECK(resolved_engine(with_engine(p, SimEngine::planar_kernel).sim) ==
          SimEngine::planar_kernel);
  }
}

TEST_CASE(
    "kernel: the coordinates are Simbody's: same count, same joint and root columns, same initial "
    "state") {
  for (const std::string& n : planar_projects()) {
    INFO(n);
    const Project p = test::shipped_project(n);
    SimModel simbody(with_engine(p, SimEngine::simbody), test::shipped_scales());
    SimModel kernel(with_engine(p, SimEngine::planar_kernel), test::shipped_scales());
    REQUIRE(kernel.engine() == SimEngine::planar_kernel);
    REQUIRE(simbody.engine() == SimEngine::simbody);
    Simulator a(simbody), b(kernel);
    const SimSnapshot sa = a.snapshot(), sb = b.snapshot();
    REQUIRE(sa.q.size() == sb.q.size());
    CHECK(relative_gap(sb.q, sa.q) < 1e-15);
    CHECK(relative_gap(sb.u, sa.u) < 1e-15);
    CHECK(sb.setpoint == sa.setpoint);
    std::vector<double> ja, jb;
    a.joint_angles(ja);
    b.joint_angles(jb);
    CHECK(ja == jb);
  }
}

TEST_CASE(
    "kernel: from random states one step builds Simbody's mass matrix, forces and implicit system "
    "(1e-12) "
    "and lands on its state (positions 1e-13, rates 1e-12)") {
  Rng rng(20261221);
  int steps = 0, with_contacts = 0, rejected = 0;
  for (const std::string& n : planar_projects()) {
    const Project p = test::shipped_project(n);
    SimModel simbody(with_engine(p, SimEngine::simbody), test::shipped_scales());
    SimModel kernel(with_engine(p, SimEngine::planar_kernel), test::shipped_scales());
    Simulator a(simbody), b(kernel);
    b.record_step_terms();
    for (int trial = 0; trial < 8; ++trial) {
      INFO(n << " trial " << trial);
      a.reset();
      b.reset();
      const SimSnapshot start = random_state(a, *kernel.kernel(), rng);
      a.restore(start);
      b.restore(start);
      std::vector<BodyContactForce> contacts;
      a.body_contacts(contacts);
      with_contacts += contacts.empty() ? 0 : 1;
      // A random state may overlap two links deeply: then both engines
      // reject the step alike.
      bool diverged = false;
      try {
        a.step();
      } catch (const SimulationDiverged&) {
        diverged = true;
      }
      if (diverged) {
        CHECK_THROWS_AS(b.step(), SimulationDiverged);
        ++rejected;
        continue;
      }
      b.step();
      ++steps;
      const StepTerms ta = a.last_step_terms(), tb = b.last_step_terms();
      CHECK(relative_gap(tb.mass, ta.mass) < 1e-12);
      CHECK(relative_gap(tb.force, ta.force) < 1e-12);
      CHECK(relative_gap(tb.system, ta.system) < 1e-12);
      CHECK(relative_gap(tb.du, ta.du) < 1e-12);
      const SimSnapshot ea = a.snapshot(), eb = b.snapshot();
      // Rates: the kernel sums the friction terms body by body up the tree
      // (Simbody's path: contact by contact), and the implicit solve's
      // condition carries that rounding into du: the worst trial measured
      // 2.2e-13 (4.7e-12 m/s of 22 m/s); positions move by h u and keep 1e-13.
      CHECK(relative_gap(eb.q, ea.q) < 1e-13);
      CHECK(relative_gap(eb.u, ea.u) < 1e-12);
      CHECK(relative_gap(eb.setpoint, ea.setpoint) == 0.0);
      CHECK(relative_gap(eb.integral, ea.integral) < 1e-13);
    }
  }
  CHECK(steps >= 160);
  CHECK(rejected <= 4);
  CHECK(with_contacts > 0);  // walls and objects were among the states
}

namespace {

struct RunEnd {
  Vec2 com, start;
  double heading = 0.0;  // rad, unwrapped body heading
};

// 10 s of the project's open-loop gait, or of seeded uniform random servo
// targets at the control rate (policy tasks).
RunEnd run_10s(const Project& p, SimEngine engine, std::uint64_t seed) {
  SimModel model(with_engine(p, engine), test::shipped_scales());
  Simulator sim(model);
  if (p.task.type == TaskType::open_loop || p.task.type == TaskType::none) {
    const OpenLoopRun run = run_open_loop(sim, 10.0, 0.5);
    return {run.summary.final_com, run.summary.initial_com, run.summary.heading_change};
  }
  Rng rng(seed);
  RunEnd end;
  end.start = sim.center_of_mass();
  std::vector<LinkPose> links;
  sim.link_poses(links);
  double last = body_heading(p, links), unwrapped = 0.0;
  std::vector<double> targets(model.joint_count());
  const int periods = static_cast<int>(std::lround(10.0 * p.sim.control_rate));
  for (int k = 0; k < periods; ++k) {
    for (int j = 0; j < model.joint_count(); ++j)
      targets[j] =
          model.servo(j).lower + (model.servo(j).upper - model.servo(j).lower) * rng.uniform();
    sim.set_targets(targets);
    sim.run(model.steps_per_control());
    sim.link_poses(links);
    const double now = body_heading(p, links);
    unwrapped += wrap_pi(now - last);
    last = now;
  }
  end.com = sim.center_of_mass();
  end.heading = unwrapped;
  return end;
}

}  // namespace

// Simbody's own spread: the same run with one link's mass one ulp off
// (variant v: link v / 2 of the first links, heavier for even v, lighter for odd).
constexpr int kSpreadVariants = 8;
Project one_ulp_off(Project p, int variant) {
  double& m = p.links[(variant / 2) % p.links.size()].mass;
  m = std::nextafter(m, variant % 2 == 0 ? 1e9 : 0.0);
  return p;
}

struct Gap {
  double com = 0.0;      // of the displacement
  double heading = 0.0;  // deg
};

Gap gap(const RunEnd& a, const RunEnd& b) {
  const double moved = std::max(norm(a.com - a.start), 1e-3);
  return {norm(b.com - a.com) / moved, rad_to_deg(std::abs(b.heading - a.heading))};
}

// COM within 1e-3 of the displacement and heading within 0.05 deg, or, for a
// chaotic run, within 3x Simbody's own spread: the largest gap between its
// run and the same run with one link mass one ulp off (kSpreadVariants ways).
//
// Measured 2026-12-21 (kernel gap / Simbody's spread, COM relative, heading):
// the gaits (fig2_iso_*, square-wave robots, spin, turning, chain5, chain8)
// agree to 1e-13..1e-15; fig2_directional 9.3e-5 / 3.7e-4, 0.032 / 0.021 deg;
// fig2_left_right 1.7e-4 / 4.8e-4; the S, I, Y robots and the deliveries
// under random commands 1e-7..4e-5 / 1e-7..3e-5. Three are chaotic at the
// plain bound: robot_i_maze (walls) 2.1e-3 / 2.0e-3 and 0.22 / 0.33 deg,
// chain3 7.1e-4 / 3.8e-3 and 0.24 / 0.50 deg, three_link_nav 4.9e-4 / 7.7e-4.
void check_agreement(const std::string& name, const Project& p, std::uint64_t seed) {
  const RunEnd a = run_10s(p, SimEngine::simbody, seed),
               b = run_10s(p, SimEngine::planar_kernel, seed);
  const Gap kernel = gap(a, b);
  INFO(fmt::format("{}: kernel gap COM {:.2e} of the displacement, heading {:.2e} deg", name,
                   kernel.com, kernel.heading));
  double com_bound = 1e-3, heading_bound = 0.05;
  if (!(kernel.com < com_bound && kernel.heading < heading_bound)) {
    Gap spread;
    for (int variant = 0; variant < kSpreadVariants; ++variant) {
      const Gap g = gap(a, run_10s(one_ulp_off(p, variant), SimEngine::simbody, seed));
      spread = {std::max(spread.com, g.com), std::max(spread.heading, g.heading)};
    }
    UNSCOPED_INFO(fmt::format("{}: chaotic: Simbody's 1-ulp spread COM {:.2e}, heading {:.2e} deg",
                              name, spread.com, spread.heading));
    com_bound = std::max(com_bound, 3.0 * spread.com);
    heading_bound = std::max(heading_bound, 3.0 * spread.heading);
  }
  CHECK(kernel.com < com_bound);
  CHECK(kernel.heading < heading_bound);
}

TEST_CASE(
    "kernel: 10 s of every shipped planar project agree with Simbody: COM within 1e-3 of the "
    "displacement, heading within 0.05 deg (a chaotic run: within 3x Simbody's own 1-ulp spread)") {
  for (const std::string& n : planar_projects()) check_agreement(n, test::shipped_project(n), 7);
}

TEST_CASE(
    "kernel: at 1/8 ms (the convergence tests' reference step) the gait projects agree with "
    "Simbody too") {
  for (const char* name :
       {"fig2_directional.toml", "fig2_left_right.toml", "fig2_iso_0.2.toml",
        "three_link_square_rearward.toml", "three_link_square_wall.toml", "three_link_spin.toml"}) {
    Project p = test::shipped_project(name);
    p.sim.time_step = 1.25e-4;
    check_agreement(std::string(name) + " at 1/8 ms", p, 7);
  }
}

TEST_CASE(
    "kernel: the bench chain robots (3, 5, 8 links) agree with Simbody over 10 s of their gait") {
  for (int links : {3, 5, 8}) {
    ChainSpec spec;
    spec.links = links;
    check_agreement(fmt::format("chain{}", links), make_chain_robot(spec), 1);
  }
}
