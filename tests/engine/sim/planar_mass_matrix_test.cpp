// sim/planar_mass_matrix: the stepper's mass matrix from link poses equals
// Simbody's general one on bent, moving chains.
#include <catch2/catch.hpp>

#include "engine/model/chain_robot.h"
#include "engine/sim/simulator.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("simulator: the planar mass matrix from link poses equals Simbody's") {
  ChainSpec spec;
  spec.links = 6;
  Project p = make_chain_robot(spec);
  p.links[2].mass = 0.3;
  p.links[4].width = 0.05;
  p.sim.engine = SimEngine::simbody;  // the Simbody stepper's (the kernel's: sim/kernel tests)
  SimModel model(p, test::shipped_scales());
  Simulator sim(model);
  Eigen::MatrixXd simbody, planar;
  for (int k = 0; k < 5; ++k) {
    sim.set_targets({0.9, -0.4, 1.2, -1.0, 0.5});
    sim.run(200);  // bent, moving configurations
    sim.mass_matrices(simbody, planar);
    REQUIRE(simbody.rows() == 3 + 5);
    CHECK((simbody - planar).cwiseAbs().maxCoeff() < 1e-12 * simbody.cwiseAbs().maxCoeff());
  }
}
