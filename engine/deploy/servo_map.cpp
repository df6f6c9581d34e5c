#include "engine/deploy/servo_map.h"

namespace squama {

std::vector<lx16a::ServoCalibration> servo_map(const Project& p) {
  std::vector<lx16a::ServoCalibration> out;
  for (const Joint& j : p.joints)
    out.push_back(lx16a::make_calibration(j.servo_id, j.servo_direction, j.servo_offset,
                                          j.rest_angle, j.lower, j.upper, j.name));
  return out;
}

}  // namespace squama
