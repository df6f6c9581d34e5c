// run.py, the bundle's Python runner, sends exactly the bytes the C++ encoder
// produces (dry runs), clamps what it reads to the joint limits, needs no
// pyserial for a dry run, and evaluates a squama-policy-1 policy as documented.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "engine/deploy/deploy_bundle.h"
#include "engine/deploy/servo_map.h"
#include "engine/deploy/servo_stream.h"
#include "engine/parsing/project_reader.h"
#include "engine/util/atomic_file.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

Project snake() {
  static ScaleLibrary lib = ScaleLibrary::load(test::source_dir() / "scales");
  return read_project(test::data_path("deploy/calibrated_snake.toml").string(), lib);
}

// scripts/setup installs python3: its absence is a failure, not a skip.
bool have_python() {
  static bool ok = std::system("python3 -c pass >/dev/null 2>&1") == 0;
  if (!ok) FAIL("python3 not found (scripts/setup installs it): the run.py dry-run checks cannot run");
  return ok;
}

fs::path write_bundle(const std::string& name, const DeployOptions& options) {
  fs::path dir = test::temp_dir(name) / "bundle";
  write_deploy_bundle(dir, make_deploy_bundle(snake(), options));
  return dir;
}

// `python3 -S` hides site-packages (where Debian's python3-serial lives).
lx16a::Bytes dry_run(const fs::path& dir, const std::string& args) {
  fs::path out = dir.parent_path() / "out.bin";
  auto r = test::run_command("python3 -S '" + (dir / "run.py").string() + "' --dry-run '" +
                             out.string() + "' " + args);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  std::string bytes = read_file(out);
  return lx16a::Bytes(bytes.begin(), bytes.end());
}

}  // namespace

TEST_CASE("run.py: an open-loop dry run is byte-identical to the C++ stream, by cycles and seconds") {
  if (!have_python()) return;
  Project p = snake();
  auto servos = servo_map(p);
  GaitSchedule s = make_gait_schedule(p, servos, 50.0);
  fs::path dir = write_bundle("run_py_open", {});
  CHECK(dry_run(dir, "--cycles 2") == encode_open_loop_stream(s, servos, frames_for_cycles(s, 2)));
  CHECK(dry_run(dir, "--seconds 0.73") == encode_open_loop_stream(s, servos, frames_for_seconds(s, 0.73)));
  CHECK(dry_run(dir, "--cycles 0") == encode_open_loop_stream(s, servos, 0));
  // Unbounded, a dry run would write until the disk fills: it plays one period.
  CHECK(dry_run(dir, "") == encode_open_loop_stream(s, servos, frames_for_cycles(s, 1)));
}

TEST_CASE("run.py: positions read from schedule.csv are clamped to the servo's limits") {
  if (!have_python()) return;
  Project p = snake();
  auto servos = servo_map(p);
  GaitSchedule s = make_gait_schedule(p, servos, 50.0);
  fs::path dir = write_bundle("run_py_clamp", {});
  // Servo 7 (j2) is limited to positions [367, 803]; ask run.py for 1000 and 0.
  std::string csv = read_file(dir / "schedule.csv");
  auto replace = [&](const std::string& from, const std::string& to) {
    size_t at = csv.find(from);
    REQUIRE(at != std::string::npos);
    csv.replace(at, from.size(), to);
  };
  replace("\n0.000000,7,45.000,367,20\n", "\n0.000000,7,45.000,1000,20\n");
  replace("\n0.020000,7,45.000,367,20\n", "\n0.020000,7,45.000,0,20\n");
  write_file_atomic(dir / "schedule.csv", csv);
  s.position[0][1] = 803;
  s.position[1][1] = 367;
  CHECK(dry_run(dir, "--cycles 1") == encode_open_loop_stream(s, servos, s.frames));
}

TEST_CASE("run.py: a closed-loop dry run evaluates the policy on replayed state messages") {
  if (!have_python()) return;
  Project p = snake();
  auto servos = servo_map(p);
  DeployOptions o;
  o.policy_file = test::data_path("deploy/policy_tiny.json").string();
  fs::path dir = write_bundle("run_py_closed", o);
  // The policy by hand (policy_tiny.json): h0 = tanh(2 (q0 - 0.1)), h1 = tanh(qdot0 / 2 +
  // 0.25 sin(90 deg) + 0.1); a = (h0, h1, clip(h0/2 - h1/2 + 3)); q = offset + a / 2.
  // The design input sin(90 deg) is "fixed": used as is, not (1 - 0.5) / 2 by its mean and var.
  const double q0[] = {0.3, 0.35, 0.2}, rate0[] = {0.0, 0.1, -0.3};
  std::vector<int> rest;
  for (const auto& c : servos) rest.push_back(lx16a::angle_to_position(c, c.rest));
  lx16a::Bytes expected = encode_startup(servos, rest);
  for (int k = 0; k < 3; ++k) {
    double h0 = std::tanh(2 * (q0[k] - 0.1) / std::sqrt(1 + 1e-8));
    double h1 = std::tanh(rate0[k] / std::sqrt(4 + 1e-8) + 0.25 + 0.1);
    double a[] = {h0, h1, std::clamp(0.5 * h0 - 0.5 * h1 + 3.0, -1.0, 1.0)};
    double offset[] = {0.0, 0.1745, 0.0};
    for (size_t j = 0; j < 3; ++j) {
      double q = std::clamp(offset[j] + 0.5 * a[j], servos[j].lower, servos[j].upper);
      auto packet = lx16a::move_time_write(servos[j].id, lx16a::angle_to_position(servos[j], q), 500);
      expected.insert(expected.end(), packet.begin(), packet.end());
    }
  }
  auto shutdown = encode_shutdown(servos);
  expected.insert(expected.end(), shutdown.begin(), shutdown.end());
  std::string states = test::data_path("deploy/states.jsonl").string();
  CHECK(dry_run(dir, "--state-file '" + states + "'") == expected);
}
