// Angle helpers. SI inside: radians; degrees only at I/O in *_deg fields.
#pragma once

#include <cmath>
#include <vector>

namespace squama {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Wraps to [0, 2*pi) (a tiny negative angle rounds to 2 pi after the shift: 0).
inline double wrap_two_pi(double a) {
  double w = std::fmod(a, 2.0 * kPi);
  if (w < 0) w += 2.0 * kPi;
  return w >= 2.0 * kPi ? 0.0 : w;
}

// Radians to degrees, element by element (for *_deg fields).
inline std::vector<double> to_degrees(const std::vector<double>& rad) {
  std::vector<double> out;
  out.reserve(rad.size());
  for (double r : rad) out.push_back(rad_to_deg(r));
  return out;
}

// Wraps to (-pi, pi].
inline double wrap_pi(double a) {
  double w = wrap_two_pi(a);
  return w > kPi ? w - 2.0 * kPi : w;
}

}  // namespace squama
