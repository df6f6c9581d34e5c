// bench/sim_bench: `squama bench sim` measures the robot it says it does.
// PINS: the COM displacements README's speed table reports for the 3-, 5-
// and 8-link bench robots (10 s at 1 ms), held to 1%, and their COM errors
// against the converged answer, held to 10%. A deliberate change of
// the integrator, friction or the bench robot updates them and README in the
// same commit. Speed itself is a benchmark, never asserted here.
#include <catch2/catch.hpp>

#include "engine/bench/sim_bench.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE("sim bench: the bench robots move as README's speed table says (pinned), and the JSON reports it") {
  const struct {
    int links;
    double displacement, com_error;
  } pins[] = {{3, 0.2005, 0.0317}, {5, 1.0860, 0.0149}, {8, 5.5715, 0.0259}};
  for (const auto& pin : pins) {
    const SimBenchResult r = bench_sim(pin.links, SimMode::planar, 10.0, 1, test::shipped_scales());
    INFO(pin.links << " links: " << r.com_displacement << " m");
    CHECK(r.com_displacement == Approx(pin.displacement).epsilon(0.01));
    CHECK(r.time_step == 0.001);
    CHECK(r.us_per_step > 0.0);
    // Against ROS2 at 1/16 ms: the 3- and 8-link robots miss the 2% goal at 1 ms.
    CHECK(r.com_error == Approx(pin.com_error).epsilon(0.1));
    const nlohmann::json j = bench_json(r);
    CHECK(j.at("links") == pin.links);
    CHECK(j.at("com_displacement_m").get<double>() == r.com_displacement);
    CHECK(j.at("heading_error_deg").get<double>() == r.heading_error_deg);
  }
}
