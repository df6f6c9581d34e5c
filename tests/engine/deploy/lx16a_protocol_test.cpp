// LX-16A packets against checksums computed by hand, and the angle <-> position map.
#include "engine/deploy/lx16a_protocol.h"

#include <catch2/catch.hpp>

#include "engine/util/angles.h"
#include "engine/util/user_error.h"

using namespace squama;
using lx16a::Bytes;

TEST_CASE("lx16a: packets carry LEN = params + 3 and the hand-computed checksum") {
  // MOVE_TIME_WRITE id 1, position 500 = 0x01F4, time 1000 ms = 0x03E8:
  // 1 + 7 + 1 + 0xF4 + 0x01 + 0xE8 + 0x03 = 489 = 0x1E9 -> ~0xE9 & 0xFF = 0x16.
  CHECK(lx16a::move_time_write(1, 500, 1000) == Bytes{0x55, 0x55, 0x01, 0x07, 0x01, 0xF4, 0x01, 0xE8, 0x03, 0x16});
  // LOAD id 1: 1 + 4 + 31 + 1 = 37 = 0x25 -> 0xDA.
  CHECK(lx16a::load_or_unload_write(1, true) == Bytes{0x55, 0x55, 0x01, 0x04, 0x1F, 0x01, 0xDA});
  // UNLOAD broadcast 254: 254 + 4 + 31 + 0 = 289 = 0x121 -> ~0x21 = 0xDE.
  CHECK(lx16a::load_or_unload_write(254, false) == Bytes{0x55, 0x55, 0xFE, 0x04, 0x1F, 0x00, 0xDE});
  // POS_READ id 3: 3 + 3 + 28 = 34 = 0x22 -> 0xDD.   MOVE_STOP id 2: 2 + 3 + 12 = 17 -> 0xEE.
  CHECK(lx16a::pos_read(3) == Bytes{0x55, 0x55, 0x03, 0x03, 0x1C, 0xDD});
  CHECK(lx16a::move_stop(2) == Bytes{0x55, 0x55, 0x02, 0x03, 0x0C, 0xEE});
  // Extremes: position 1000 = 0x03E8, time 30000 = 0x7530: 9+7+1+232+3+48+117 = 417 = 0x1A1 -> ~0xA1 = 0x5E.
  CHECK(lx16a::move_time_write(9, 1000, 30000) == Bytes{0x55, 0x55, 0x09, 0x07, 0x01, 0xE8, 0x03, 0x30, 0x75, 0x5E});
}

TEST_CASE("lx16a: a POS_READ reply parses, a corrupted one is rejected") {
  // id 1, position 500: 1 + 5 + 28 + 0xF4 + 0x01 = 279 = 0x117 -> 0xE8.
  Bytes reply{0x55, 0x55, 0x01, 0x05, 0x1C, 0xF4, 0x01, 0xE8};
  auto r = lx16a::parse_pos_reply(reply);
  REQUIRE(r);
  CHECK(r->id == 1);
  CHECK(r->position == 500);
  reply[7] ^= 1;
  CHECK_FALSE(lx16a::parse_pos_reply(reply));
  // Near 0 the servo reports small negative values (signed 16 bit): 0xFFFB = -5.
  Bytes neg{0x55, 0x55, 0x02, 0x05, 0x1C, 0xFB, 0xFF, 0};
  neg[7] = lx16a::checksum(2, 5, 0x1C, {0xFB, 0xFF});
  REQUIRE(lx16a::parse_pos_reply(neg));
  CHECK(lx16a::parse_pos_reply(neg)->position == -5);
}

TEST_CASE("lx16a: 240 deg span 1000 units around the centre, with direction and offset") {
  auto c = lx16a::make_calibration(1, 1, 0, 0.0, deg_to_rad(-120), deg_to_rad(120), "j");
  CHECK(c.min_position == 0);
  CHECK(c.max_position == 1000);
  CHECK(lx16a::angle_to_position(c, 0.0) == 500);
  CHECK(lx16a::angle_to_position(c, deg_to_rad(60)) == 750);
  CHECK(lx16a::angle_to_position(c, deg_to_rad(-60)) == 250);
  CHECK(lx16a::angle_to_position(c, deg_to_rad(0.24)) == 501);
  auto r = lx16a::make_calibration(1, -1, 12, deg_to_rad(10), deg_to_rad(-120), deg_to_rad(120), "j");
  CHECK(lx16a::angle_to_position(r, deg_to_rad(10)) == 512);
  CHECK(lx16a::angle_to_position(r, deg_to_rad(70)) == 262);  // 512 - 250
  CHECK(lx16a::position_to_angle(r, 262) == Approx(deg_to_rad(70)).margin(1e-12));
  CHECK(lx16a::position_exact(r, lx16a::position_to_angle(r, 733.5)) == Approx(733.5).margin(1e-9));
}

TEST_CASE("lx16a: positions clamp to the joint limits (rounded inward) and to 0..1000") {
  // Limits [-30, 45] deg -> [375, 687.5]: 687.5 rounds inward to 687.
  auto c = lx16a::make_calibration(1, 1, 0, 0.0, deg_to_rad(-30), deg_to_rad(45), "j");
  CHECK(c.min_position == 375);
  CHECK(c.max_position == 687);
  CHECK(lx16a::angle_to_position(c, deg_to_rad(90)) == 687);
  CHECK(lx16a::angle_to_position(c, deg_to_rad(-90)) == 375);
  // Reversed: [-30, 45] deg -> [312.5, 625] -> [313, 625].
  auto r = lx16a::make_calibration(1, -1, 0, 0.0, deg_to_rad(-30), deg_to_rad(45), "j");
  CHECK(r.min_position == 313);
  CHECK(r.max_position == 625);
  CHECK(lx16a::angle_to_position(r, deg_to_rad(90)) == 313);
  // Limits beyond the servo's +-120 deg stop at 0..1000.
  auto w = lx16a::make_calibration(1, 1, 0, 0.0, deg_to_rad(-150), deg_to_rad(150), "j");
  CHECK(w.min_position == 0);
  CHECK(w.max_position == 1000);
  CHECK(lx16a::angle_to_position(w, deg_to_rad(140)) == 1000);
}

TEST_CASE("lx16a: limits entirely outside the servo range are a user error naming the joint") {
  // Centre at 1000 (offset 500): [10, 20] deg -> [1041.7, 1083.3], no position left.
  CHECK_THROWS_WITH(lx16a::make_calibration(4, 1, 500, 0.0, deg_to_rad(10), deg_to_rad(20), "tail_joint"),
                    Catch::Contains("joint 'tail_joint'") && Catch::Contains("outside the servo's 0..1000"));
}
