#include "engine/deploy/gait_schedule.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/task/open_loop_gait.h"
#include "engine/util/angles.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

constexpr int kMaxPeriods = 16;
constexpr double kMoveBytes = 10.0;     // one SERVO_MOVE_TIME_WRITE packet
constexpr double kBitsPerByte = 10.0;   // 8N1
constexpr double kBusShare = 0.8;       // leave room for reads and jitter

double common_period(const Project& p) {
  double slowest = p.task.gait.front().frequency;
  for (const GaitWave& w : p.task.gait) slowest = std::min(slowest, w.frequency);
  for (int n = 1; n <= kMaxPeriods; ++n) {
    double period = n / slowest;
    bool all = std::all_of(p.task.gait.begin(), p.task.gait.end(), [&](const GaitWave& w) {
      double cycles = w.frequency * period;
      return std::abs(cycles - std::round(cycles)) < 1e-6;
    });
    if (all) return period;
  }
  throw_user_error(p.source_file, 0, "task.gait",
                   fmt::format("the gait frequencies share no period within {} periods of the "
                               "slowest wave ({} Hz); use commensurate frequencies",
                               kMaxPeriods, slowest));
}

}  // namespace

GaitSchedule make_gait_schedule(const Project& p, const std::vector<lx16a::ServoCalibration>& servos,
                                double rate) {
  if (p.task.type != TaskType::open_loop || p.task.gait.empty())
    throw_user_error(p.source_file, 0, "task.type",
                     "an open-loop bundle needs task.type = \"open_loop\" with [[task.gait]] "
                     "entries (closed-loop bundles take --policy)");
  if (!(rate > 0 && std::isfinite(rate))) throw UserError(fmt::format("--rate must be > 0 Hz (got {})", rate));
  double fastest = 0;
  for (const GaitWave& w : p.task.gait) fastest = std::max(fastest, w.frequency);
  if (rate < 4 * fastest)
    throw UserError(fmt::format("--rate {} Hz is too slow for a {} Hz gait; use at least {} Hz "
                                "(4 frames per wave period)",
                                rate, fastest, 4 * fastest));
  double max_rate = kBusShare * lx16a::kBaud / (kBitsPerByte * kMoveBytes * double(servos.size()));
  if (rate > max_rate)
    throw UserError(fmt::format("--rate {} Hz exceeds what the {} baud bus carries for {} servos; "
                                "use at most {:.0f} Hz",
                                rate, lx16a::kBaud, servos.size(), std::floor(max_rate)));
  GaitSchedule s;
  s.period = common_period(p);
  s.frames = std::max(1, static_cast<int>(std::lround(s.period * rate)));
  s.interval = s.period / s.frames;
  s.move_time_ms = static_cast<int>(std::lround(s.interval * 1000.0));
  std::vector<double> q(p.joints.size());
  for (int k = 0; k < s.frames; ++k) {
    gait_references(p, k * s.interval, q);
    std::vector<int> pos;
    for (size_t j = 0; j < q.size(); ++j) pos.push_back(lx16a::angle_to_position(servos[j], q[j]));
    s.target.push_back(q);
    s.position.push_back(pos);
  }
  return s;
}

std::string schedule_csv(const GaitSchedule& s, const std::vector<lx16a::ServoCalibration>& servos) {
  std::string out = "time_s,servo_id,target_deg,position,move_time_ms\n";
  for (int k = 0; k < s.frames; ++k)
    for (size_t j = 0; j < servos.size(); ++j)
      out += fmt::format("{:.6f},{},{:.3f},{},{}\n", k * s.interval, servos[j].id,
                         rad_to_deg(s.target[k][j]), s.position[k][j], s.move_time_ms);
  return out;
}

}  // namespace squama
