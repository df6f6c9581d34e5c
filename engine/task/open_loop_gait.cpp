#include "engine/task/open_loop_gait.h"

#include <algorithm>
#include <cmath>

#include "engine/util/angles.h"
#include "engine/util/check.h"

namespace squama {

double wave_value(const GaitWave& w, double t) {
  double s = std::sin(2.0 * kPi * w.frequency * t + w.phase);
  if (w.wave == Wave::square) {
    // Phase position in [0, 1): first half +1, second half -1 (exact at the edges).
    double cycles = w.frequency * t + w.phase / (2.0 * kPi);
    double frac = cycles - std::floor(cycles);
    s = frac < 0.5 ? 1.0 : -1.0;
  }
  return w.offset + w.amplitude * s;
}

void gait_references(const Project& p, double t, std::vector<double>& out) {
  SQUAMA_ASSERT(out.size() == p.joints.size(), "one reference per joint");
  for (size_t j = 0; j < p.joints.size(); ++j) out[j] = p.joints[j].rest_angle;
  for (const GaitWave& w : p.task.gait) out[w.joint] += wave_value(w, t);
  for (size_t j = 0; j < p.joints.size(); ++j)
    out[j] = std::clamp(out[j], p.joints[j].lower, p.joints[j].upper);
}

}  // namespace squama
