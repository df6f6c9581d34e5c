// bench/accuracy_bench: `squama bench accuracy` measures what README's
// integrator table says. Against ROS2 at 1/16 ms, implicit Euler:
//   1 ms:   COM error 0.20 / 1.49 / 0.68 / 0.07% (square wave, 5-link sine,
//           Fig. 2, contact), heading error 4.06 / 1.52 / 0.03 / 0.79 deg;
//   0.5 ms: COM 0.13 / 1.23 / 0.26 / 0.05%, heading 1.86 / 0.29 / 0.01 / 0.52.
// So the default 1 ms holds the 2% COM goal on every case and misses
// its 2 deg heading goal on the square-wave robot; 0.5 ms holds both. ROS2 at
// 1 ms is 9-41% off in COM on these anisotropic robots (friction's kink at
// zero speed): the bound below fails if it ever becomes the better scheme
// unnoticed, or if the reference drifts.
#include <catch2/catch.hpp>

#include "engine/bench/accuracy_bench.h"
#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE(
    "accuracy bench: implicit Euler at 1 ms holds 2% COM on every case, the square wave needs 0.5 "
    "ms for 2 deg") {
  const ScaleLibrary& scales = test::shipped_scales();
  const std::vector<AccuracyCase> cases = accuracy_cases(scales);
  REQUIRE(cases.size() == 4);
  const std::vector<Scheme> schemes = {{Integrator::implicit_euler, 0.001},
                                       {Integrator::implicit_euler, 0.0005},
                                       {Integrator::rosenbrock2, 0.001}};
  for (const AccuracyCase& c : cases) {
    const std::vector<AccuracyResult> r = measure_accuracy(c, schemes, scales);
    REQUIRE(r.size() == 3);
    INFO(c.name << ": 1 ms " << 100 * r[0].com_error << "%, " << r[0].heading_error_deg
                << " deg; 0.5 ms " << 100 * r[1].com_error << "%, " << r[1].heading_error_deg
                << " deg; ROS2 1 ms " << 100 * r[2].com_error << "%");
    CHECK(r[0].diverged.empty());
    CHECK(r[0].reference_com_m > 0.1);
    CHECK(r[0].com_error <= 0.02);
    CHECK(r[1].com_error <= 0.02);
    CHECK(r[1].heading_error_deg <= 2.0);
    CHECK(r[2].com_error > 0.05);
    if (c.name == "square_wave_rearward")
      CHECK(r[0].heading_error_deg == Approx(4.06).margin(0.2));
    else
      CHECK(r[0].heading_error_deg <= 2.0);
    const nlohmann::json j = accuracy_json(r[0]);
    CHECK(j.at("case") == c.name);
    CHECK(j.at("integrator") == "implicit_euler");
    CHECK(j.at("reference_step").get<double>() == kReferenceStep);
    CHECK(j.at("heading_error_deg").get<double>() == r[0].heading_error_deg);
  }
}
