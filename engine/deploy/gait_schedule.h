// An open-loop gait sampled for playback on servos: one common period of every
// wave, cut into equal frames; each frame commands every servo to the gait
// reference at the frame's start, to be reached over one frame interval.
// The runner loops the period (frame k is sent k * interval after start).
#pragma once

#include <string>
#include <vector>

#include "engine/deploy/lx16a_protocol.h"
#include "engine/model/project.h"

namespace squama {

constexpr double kDefaultScheduleRate = 50.0;  // Hz: 20 ms frames, well below bus capacity

struct GaitSchedule {
  double period = 0.0;    // s, smallest common period of all waves (<= 16 periods of the slowest)
  int frames = 0;         // per period
  double interval = 0.0;  // s, period / frames (the nearest to 1/rate that divides the period)
  int move_time_ms = 0;   // round(interval * 1000)
  std::vector<std::vector<double>> target;  // [frame][joint] rad, clamped to joint limits
  std::vector<std::vector<int>> position;   // [frame][joint] servo units, clamped
};

// Throws UserError when the task is not open_loop, the waves share no period,
// the rate is below 4x the fastest wave, or the bus (115200 baud) cannot carry
// `rate` frames per second for every servo.
GaitSchedule make_gait_schedule(const Project& project,
                                const std::vector<lx16a::ServoCalibration>& servos, double rate_hz);

// CSV, header time_s,servo_id,target_deg,position,move_time_ms; one row per frame and servo.
std::string schedule_csv(const GaitSchedule& schedule,
                         const std::vector<lx16a::ServoCalibration>& servos);

}  // namespace squama
