// The friction force on one contact: polygon support, speed regularization,
// scale orientation. Allocation-free; a few dot products per call.
#pragma once

#include <cmath>

#include "engine/friction/friction_polygon.h"

namespace squama {

struct FrictionLaw {
  // Speed regularization |v|/sqrt(|v|^2 + eps^2) [m/s]. Must exceed
  // mu*g*dt/2 for explicit stepping not to chatter (DESIGN.md).
  double eps = 0.01;
  // Softmax temperature of the smoothed support; 0 selects the exact rule.
  double temperature = 0.0;
};

// |v|/sqrt(|v|^2+eps^2): 0 at rest, -> 1 when sliding fast.
inline double speed_factor(double speed, double eps) {
  return eps > 0.0 ? speed / std::sqrt(speed * speed + eps * eps) : (speed > 0.0 ? 1.0 : 0.0);
}

// Friction force [N] in the frame where `v` [m/s] is given, for a scale whose
// frame is rotated by `angle` (cosine c, sine s) relative to that frame, and
// normal force fn [N].
inline Vec2 friction_force(const FrictionPolygon& polygon, const FrictionLaw& law, Vec2 v,
                           double c, double s, double fn) {
  double speed = norm(v);
  if (speed == 0.0 || fn <= 0.0) return {0.0, 0.0};
  Vec2 v_scale = rotate(v, c, -s);
  Vec2 unit = law.temperature > 0.0 ? support_smoothed(polygon, v_scale, law.temperature)
                                    : support_exact(polygon, v_scale);
  return (fn * speed_factor(speed, law.eps)) * rotate(unit, c, s);
}

}  // namespace squama
