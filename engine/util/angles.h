// Angle helpers. SI inside: radians; degrees only at I/O in *_deg fields.
#pragma once

#include <cmath>

namespace squama {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Wraps to [0, 2*pi).
inline double wrap_two_pi(double a) {
  double w = std::fmod(a, 2.0 * kPi);
  return w < 0 ? w + 2.0 * kPi : w;
}

// Wraps to (-pi, pi].
inline double wrap_pi(double a) {
  double w = wrap_two_pi(a);
  return w > kPi ? w - 2.0 * kPi : w;
}

}  // namespace squama
