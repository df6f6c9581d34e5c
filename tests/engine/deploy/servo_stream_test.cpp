// The C++ stream is the contract run.py must reproduce byte for byte.
#include "engine/deploy/servo_stream.h"

#include <catch2/catch.hpp>

#include "engine/deploy/servo_map.h"
#include "engine/parsing/project_reader.h"
#include "test_paths.h"

using namespace squama;

namespace {
Project rearward() {
  static ScaleLibrary lib = ScaleLibrary::load(test::source_dir() / "scales");
  return read_project(test::project_path("three_link_square_rearward.toml").string(), lib);
}
}  // namespace

TEST_CASE("servo stream: load, ramp to frame 0, looped frames, stop and unload") {
  Project p = rearward();
  auto servos = servo_map(p);
  GaitSchedule s = make_gait_schedule(p, servos, 50.0);
  long long frames = frames_for_cycles(s, 2) + 1;  // 2 periods and the first frame again
  lx16a::Bytes b = encode_open_loop_stream(s, servos, frames);
  const size_t head = 2 * 7 + 2 * 10, tail = 2 * 6 + 2 * 7;
  REQUIRE(b.size() == head + size_t(frames) * 2 * 10 + tail);
  lx16a::Bytes start(b.begin(), b.begin() + 7);
  CHECK(start == lx16a::load_or_unload_write(1, true));
  lx16a::Bytes ramp(b.begin() + 14, b.begin() + 24);
  CHECK(ramp == lx16a::move_time_write(1, 875, kStartupMs));
  auto frame_packet = [&](long long k, size_t j) {
    auto at = b.begin() + long(head + size_t(k) * 20 + j * 10);
    return lx16a::Bytes(at, at + 10);
  };
  CHECK(frame_packet(13, 0) == lx16a::move_time_write(1, 125, 20));
  CHECK(frame_packet(50, 1) == frame_packet(0, 1));  // looped
  lx16a::Bytes end(b.end() - 7, b.end());
  CHECK(end == lx16a::load_or_unload_write(2, false));
}

TEST_CASE("servo stream: --seconds T sends ceil(T / interval) frames") {
  Project p = rearward();
  GaitSchedule s = make_gait_schedule(p, servo_map(p), 50.0);
  CHECK(frames_for_seconds(s, 1.0) == 50);
  CHECK(frames_for_seconds(s, 0.03) == 2);
  CHECK(frames_for_seconds(s, 0.0) == 0);
  CHECK(frames_for_cycles(s, 3) == 75);
}
