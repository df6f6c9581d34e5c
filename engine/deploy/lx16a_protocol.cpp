#include "engine/deploy/lx16a_protocol.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/util/angles.h"
#include "engine/util/check.h"
#include "engine/util/user_error.h"

namespace squama::lx16a {

std::uint8_t checksum(int id, int length, std::uint8_t command, const Bytes& params) {
  unsigned sum = static_cast<unsigned>(id) + static_cast<unsigned>(length) + command;
  for (std::uint8_t b : params) sum += b;
  return static_cast<std::uint8_t>(~sum & 0xFFu);
}

Bytes packet(int id, std::uint8_t command, const Bytes& params) {
  SQUAMA_ASSERT(id >= 0 && id <= kBroadcastId, "LX-16A ids are 0..254");
  SQUAMA_ASSERT(params.size() <= 7, "LX-16A packets carry at most 7 parameter bytes");
  const int length = static_cast<int>(params.size()) + 3;
  Bytes out;
  out.reserve(params.size() + 6);
  for (std::uint8_t b : {std::uint8_t{0x55}, std::uint8_t{0x55}, static_cast<std::uint8_t>(id),
                         static_cast<std::uint8_t>(length), command})
    out.push_back(b);
  for (std::uint8_t b : params) out.push_back(b);
  out.push_back(checksum(id, length, command, params));
  return out;
}

namespace {
std::uint8_t lo(int v) { return static_cast<std::uint8_t>(v & 0xFF); }
std::uint8_t hi(int v) { return static_cast<std::uint8_t>((v >> 8) & 0xFF); }
}  // namespace

Bytes move_time_write(int id, int position, int time_ms) {
  SQUAMA_ASSERT(position >= kPositionMin && position <= kPositionMax, "position must be clamped");
  SQUAMA_ASSERT(time_ms >= 0 && time_ms <= kMoveTimeMaxMs, "move time must be 0..30000 ms");
  return packet(id, kMoveTimeWrite, {lo(position), hi(position), lo(time_ms), hi(time_ms)});
}

Bytes move_stop(int id) { return packet(id, kMoveStop); }
Bytes pos_read(int id) { return packet(id, kPosRead); }
Bytes load_or_unload_write(int id, bool load) {
  return packet(id, kLoadOrUnloadWrite, {static_cast<std::uint8_t>(load ? 1 : 0)});
}

std::optional<PositionReply> parse_pos_reply(const Bytes& b) {
  if (b.size() < 8 || b[0] != 0x55 || b[1] != 0x55 || b[3] != 5 || b[4] != kPosRead)
    return std::nullopt;
  if (checksum(b[2], b[3], b[4], {b[5], b[6]}) != b[7]) return std::nullopt;
  auto raw = static_cast<std::int16_t>(static_cast<std::uint16_t>(b[5] | (b[6] << 8)));
  return PositionReply{b[2], raw};
}

double position_exact(const ServoCalibration& c, double q) {
  return kPositionCentre + c.centre_offset +
         c.direction * (q - c.rest) / deg_to_rad(kRangeDeg) * (kPositionMax - kPositionMin);
}

double position_to_angle(const ServoCalibration& c, double position) {
  return c.rest + c.direction * (position - kPositionCentre - c.centre_offset) /
                      (kPositionMax - kPositionMin) * deg_to_rad(kRangeDeg);
}

int angle_to_position(const ServoCalibration& c, double q) {
  double p = std::round(position_exact(c, q));
  return static_cast<int>(std::clamp(p, double(c.min_position), double(c.max_position)));
}

ServoCalibration make_calibration(int id, int direction, int centre_offset, double rest,
                                  double lower, double upper, const std::string& joint) {
  SQUAMA_ASSERT(direction == 1 || direction == -1, "servo direction is +1 or -1");
  ServoCalibration c{id, direction, centre_offset, rest, lower, upper};
  double a = position_exact(c, lower), b = position_exact(c, upper);
  // Rounded inward (with a little slack for round-off) so a clamped command
  // never leaves the joint limits.
  int min_p = static_cast<int>(std::ceil(std::min(a, b) - 1e-9));
  int max_p = static_cast<int>(std::floor(std::max(a, b) + 1e-9));
  c.min_position = std::max(min_p, kPositionMin);
  c.max_position = std::min(max_p, kPositionMax);
  if (c.min_position > c.max_position)
    throw UserError(fmt::format(
        "joint '{}': limits [{:.1f}, {:.1f}] deg map to servo positions [{}, {}], outside the "
        "servo's 0..1000 (0..240 deg); adjust limits_deg, rest_angle_deg or servo_offset",
        joint, rad_to_deg(lower), rad_to_deg(upper), min_p, max_p));
  return c;
}

}  // namespace squama::lx16a
