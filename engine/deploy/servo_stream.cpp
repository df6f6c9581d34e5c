#include "engine/deploy/servo_stream.h"

#include <cmath>

namespace squama {

namespace {
void append(lx16a::Bytes& out, const lx16a::Bytes& packet) {
  out.insert(out.end(), packet.begin(), packet.end());
}
}  // namespace

long long frames_for_cycles(const GaitSchedule& s, long long cycles) { return cycles * s.frames; }

long long frames_for_seconds(const GaitSchedule& s, double seconds) {
  // Same double arithmetic as run.py (the manifest stores interval at full precision).
  return static_cast<long long>(std::ceil(seconds / s.interval - 1e-9));
}

lx16a::Bytes encode_startup(const std::vector<lx16a::ServoCalibration>& servos,
                            const std::vector<int>& first) {
  lx16a::Bytes out;
  for (const auto& c : servos) append(out, lx16a::load_or_unload_write(c.id, true));
  for (size_t j = 0; j < servos.size(); ++j)
    append(out, lx16a::move_time_write(servos[j].id, first[j], kStartupMs));
  return out;
}

lx16a::Bytes encode_shutdown(const std::vector<lx16a::ServoCalibration>& servos) {
  lx16a::Bytes out;
  for (const auto& c : servos) append(out, lx16a::move_stop(c.id));
  for (const auto& c : servos) append(out, lx16a::load_or_unload_write(c.id, false));
  return out;
}

lx16a::Bytes encode_open_loop_stream(const GaitSchedule& s,
                                     const std::vector<lx16a::ServoCalibration>& servos,
                                     long long frames) {
  lx16a::Bytes out = encode_startup(servos, s.position.front());
  for (long long k = 0; k < frames; ++k) {
    const std::vector<int>& pos = s.position[static_cast<size_t>(k % s.frames)];
    for (size_t j = 0; j < servos.size(); ++j)
      append(out, lx16a::move_time_write(servos[j].id, pos[j], s.move_time_ms));
  }
  append(out, encode_shutdown(servos));
  return out;
}

}  // namespace squama
