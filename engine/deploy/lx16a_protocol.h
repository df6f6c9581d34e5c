// Hiwonder LX-16A serial bus servo protocol (half-duplex UART, 115200 baud 8N1).
// A packet is  55 55 ID LEN CMD params... CHK  with LEN = params + 3 and
// CHK = ~(ID + LEN + CMD + sum(params)) & 0xFF. Multi-byte values are little endian.
// Also: the joint-angle <-> servo-position mapping used by deployment bundles.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace squama::lx16a {

using Bytes = std::vector<std::uint8_t>;

constexpr int kBaud = 115200;
constexpr int kBroadcastId = 254;
constexpr int kPositionMin = 0;
constexpr int kPositionMax = 1000;    // 0..1000 spans 0..240 deg
constexpr int kPositionCentre = 500;
constexpr double kRangeDeg = 240.0;
constexpr int kMoveTimeMaxMs = 30000;

enum Command : std::uint8_t {
  kMoveTimeWrite = 1,   // params: position lo, hi, time lo, hi
  kMoveStop = 12,       // no params
  kPosRead = 28,        // no params; reply params: position lo, hi (signed 16 bit)
  kLoadOrUnloadWrite = 31,  // params: 1 = torque on (load), 0 = off (unload)
};

// ~(id + length + command + sum(params)) & 0xFF.
std::uint8_t checksum(int id, int length, std::uint8_t command, const Bytes& params);
// The whole packet. id 0..254; params at most 7 bytes (LEN <= 10).
Bytes packet(int id, std::uint8_t command, const Bytes& params = {});

// Position 0..1000 and time 0..30000 ms are checked (InternalError otherwise:
// callers clamp first, see ServoCalibration).
Bytes move_time_write(int id, int position, int time_ms);
Bytes move_stop(int id);
Bytes pos_read(int id);
Bytes load_or_unload_write(int id, bool load);

// Parses a POS_READ reply (55 55 ID 5 28 lo hi CHK) from the start of `bytes`;
// nullopt when the header, length, command or checksum is wrong.
struct PositionReply {
  int id = 0;
  int position = 0;  // signed: the servo reports slightly negative values near 0
};
std::optional<PositionReply> parse_pos_reply(const Bytes& bytes);

// How one joint maps to its servo. A joint angle q [rad] maps to
//   position = centre_position + direction * (q - rest) / 240 deg * 1000,
// rounded to the nearest unit, then clamped to [min_position, max_position]:
// the joint limits converted (rounded inward) intersected with 0..1000.
struct ServoCalibration {
  int id = 1;
  int direction = 1;        // +1 or -1
  int centre_offset = 0;    // position units added to 500 (mechanical trim)
  double rest = 0.0;        // rad, the joint angle at the servo centre
  double lower = 0.0;       // rad, joint limits
  double upper = 0.0;
  int min_position = kPositionMin;
  int max_position = kPositionMax;
};

// Fills min/max_position from the limits; throws UserError naming `joint` when
// the limits leave no position inside 0..1000.
ServoCalibration make_calibration(int id, int direction, int centre_offset, double rest,
                                  double lower, double upper, const std::string& joint);

// Unrounded, unclamped position of joint angle q [rad].
double position_exact(const ServoCalibration& c, double q);
// Rounded and clamped position of joint angle q [rad].
int angle_to_position(const ServoCalibration& c, double q);
// Joint angle [rad] of a servo position (inverse of position_exact).
double position_to_angle(const ServoCalibration& c, double position);

}  // namespace squama::lx16a
