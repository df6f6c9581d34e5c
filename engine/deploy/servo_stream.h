// The exact bytes the bundle's run.py sends for open-loop playback (and writes
// with --dry-run), so the C++ side can check the runner byte for byte:
//   1. LOAD_OR_UNLOAD_WRITE(1) to every servo, in joint order;
//   2. SERVO_MOVE_TIME_WRITE to frame 0's positions over kStartupMs;
//   3. frames 0..count-1 (looping the period): one move per servo, over move_time_ms;
//   4. SERVO_MOVE_STOP to every servo, then LOAD_OR_UNLOAD_WRITE(0) (unload).
// Step 4 also runs when the runner is interrupted (Ctrl-C).
#pragma once

#include <vector>

#include "engine/deploy/gait_schedule.h"
#include "engine/deploy/lx16a_protocol.h"

namespace squama {

constexpr int kStartupMs = 1500;  // ramp from wherever the servos are to the first frame

// Frames sent for `cycles` periods, or for `seconds` of playback: ceil(seconds / interval).
long long frames_for_cycles(const GaitSchedule& schedule, long long cycles);
long long frames_for_seconds(const GaitSchedule& schedule, double seconds);

lx16a::Bytes encode_startup(const std::vector<lx16a::ServoCalibration>& servos,
                            const std::vector<int>& first_positions);
lx16a::Bytes encode_shutdown(const std::vector<lx16a::ServoCalibration>& servos);
lx16a::Bytes encode_open_loop_stream(const GaitSchedule& schedule,
                                     const std::vector<lx16a::ServoCalibration>& servos,
                                     long long frames);

}  // namespace squama
