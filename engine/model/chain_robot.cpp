#include "engine/model/chain_robot.h"

#include <fmt/format.h>

#include "engine/model/enum_names.h"
#include "engine/util/angles.h"

namespace squama {

Project make_chain_robot(const ChainSpec& c) {
  Project p;
  p.name = fmt::format("chain{}", c.links);
  p.source_file = fmt::format("<chain {}>", c.links);
  for (int i = 0; i < c.links; ++i)
    p.links.push_back({fmt::format("link{}", i), c.length, c.width, c.height, c.mass, c.scale, false, 0});
  for (int i = 0; i + 1 < c.links; ++i) {
    Joint j;
    j.name = fmt::format("joint{}", i);
    j.parent = i;
    j.child = i + 1;
    j.parent_anchor = {-0.5 * c.length, 0.0};
    j.child_anchor = {0.5 * c.length, 0.0};
    j.servo_id = i + 1;
    j.kp = c.kp;
    j.kd = c.kd;
    p.joints.push_back(j);
    GaitWave w;
    w.joint = i;
    w.wave = value_of(wave_names(), c.wave, Wave::sine);
    w.amplitude = deg_to_rad(c.amplitude_deg);
    w.frequency = c.frequency;
    w.phase = -deg_to_rad(c.phase_lag_deg) * i;
    p.task.gait.push_back(w);
  }
  p.task.type = TaskType::open_loop;
  p.design.orientation.assign(c.links, 0.0);
  p.design.frozen.assign(c.links, false);
  return p;
}

}  // namespace squama
