// Pull-test measurements become a measured scale: per-direction mean and sample
// std of friction/normal, interpolated on the circle to the 8 profile points.
#include "engine/scale/scale_import.h"

#include <catch2/catch.hpp>

#include "engine/scale/scale_library.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"
#include "test_paths.h"

using namespace squama;

namespace {
std::string data(const std::string& name) { return test::data_path("measurements/" + name).string(); }
std::string error_of(const std::string& file) {
  try {
    read_measurements(file);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("scale import: mean and sample std per direction, extra columns ignored") {
  auto d = read_measurements(data("sawtooth_pull.csv"));
  REQUIRE(d.size() == 8);
  CHECK(d[0].direction_deg == 0.0);
  CHECK(d[1].direction_deg == 30.0);
  CHECK(d[0].trials == 3);
  CHECK(d[0].mu == Approx(0.20).margin(1e-5));
  CHECK(d[0].mu_std == Approx(0.01).margin(1e-5));  // 0.21, 0.19, 0.20 with n - 1
  CHECK(d[1].mu_std == Approx(0.02).margin(1e-5));
}

TEST_CASE("scale import: profile points between measurements are interpolated on the circle") {
  auto d = read_measurements(data("sawtooth_pull.csv"));
  FrictionProfile mu = profile_from_measurements(d, false);
  // Measured means: 0:0.20 30:0.42 90:0.80 150:0.97 180:1.00 210:0.95 270:0.80 330:0.40.
  const FrictionProfile expected{0.20, 0.42 + 0.25 * 0.38, 0.80, 0.80 + 0.75 * 0.17,
                                 1.00, 0.95 - 0.25 * 0.15, 0.80, 0.80 - 0.75 * 0.40};
  for (int k = 0; k < kProfilePoints; ++k) CHECK(mu[k] == Approx(expected[k]).margin(1e-5));
  // Wrapping: 0 deg lies between 330 and 30 when 0 itself is not measured.
  std::vector<DirectionStats> w{{30, 0.4, 0, 2}, {150, 1.0, 0, 2}, {270, 0.7, 0, 2}, {330, 0.2, 0, 2}};
  CHECK(profile_from_measurements(w, false)[0] == Approx(0.3).margin(1e-12));
  // 315 deg: between 270 (0.7) and 330 (0.2), three quarters of the way.
  CHECK(profile_from_measurements(w, false)[7] == Approx(0.7 - 0.75 * 0.5).margin(1e-12));
}

TEST_CASE("scale import: the written file reads back as a measured scale, naming the part that was measured") {
  auto d = read_measurements(data("sawtooth_pull.csv"));
  ScaleImport s{"sawtooth_measured", "", "tests/data/measurements/sawtooth_pull.csv", 12.0, 8.0,
                "meshes/scale_sawtooth.stl", "PLA \"matte\""};
  auto path = test::temp_dir("scale_import") / "sawtooth_measured.toml";
  write_file_atomic(path, measured_scale_toml(s, d));
  ScaleType t = read_scale_file(path);
  CHECK(t.id == "sawtooth_measured");
  CHECK(t.provenance == "measured");
  CHECK(t.measurements == "tests/data/measurements/sawtooth_pull.csv");
  CHECK(t.mu[2] == Approx(0.80).margin(1e-5));
  REQUIRE(t.mu_std);
  CHECK((*t.mu_std)[0] == Approx(0.01).margin(1e-5));
  CHECK(t.footprint_length_mm == 12.0);
  CHECK(t.footprint_width_mm == 8.0);
  CHECK(t.mesh == "meshes/scale_sawtooth.stl");
  CHECK(t.material == "PLA \"matte\"");
  s.mesh = s.material = "";  // neither given: neither written
  write_file_atomic(path, measured_scale_toml(s, d));
  CHECK(read_scale_file(path).mesh.empty());
  CHECK(read_scale_file(path).material.empty());
}

TEST_CASE("scale import: every bad row is reported with its line number") {
  std::string f = data("bad_rows.csv");
  std::string e = error_of(f);
  CHECK(e.find(f + ":5: normal_load_n: must be > 0 N (got 0)") != std::string::npos);
  CHECK(e.find(f + ":6: friction_force_n: 'abc' is not a finite number") != std::string::npos);
  CHECK(e.find(f + ":11: has 2 fields, the header has 4") != std::string::npos);
  CHECK(e.find(f + ":10: trial: direction 270 deg has only 1 trial") != std::string::npos);
}

TEST_CASE("scale import: too few directions or a gap over 135 deg is rejected") {
  std::string e = error_of(data("gap.csv"));
  CHECK(e.find("no measurement between 90 and 270 deg (a 180 deg gap; at most 135 allowed)") != std::string::npos);
  auto dir = test::temp_dir("scale_import_bad");
  write_file_atomic(dir / "two.csv", "direction_deg,normal_load_n,friction_force_n,trial\n0,1,1,a\n0,1,1,b\n180,1,1,a\n180,1,1,b\n");
  CHECK(error_of((dir / "two.csv").string()).find("2 distinct directions; need at least 3") != std::string::npos);
  write_file_atomic(dir / "cols.csv", "direction_deg,load,friction_force_n,trial\n");
  CHECK(error_of((dir / "cols.csv").string()).find(":1: normal_load_n: missing column") != std::string::npos);
  write_file_atomic(dir / "dup.csv", "direction_deg,normal_load_n,friction_force_n,trial\n0,1,1,a\n360,1,1,a\n");
  CHECK(error_of((dir / "dup.csv").string()).find(":3: trial: trial 'a' at 0 deg already given on line 2") != std::string::npos);
}
