#include "engine/task/observation_layout.h"

namespace squama {

using nlohmann::json;

json observation_layout(const Project& p) {
  const int links = static_cast<int>(p.links.size());
  const int joints = static_cast<int>(p.joints.size());
  json layout = json::array({{{"name", "cos_orientation"}, {"size", links}},
                             {{"name", "sin_orientation"}, {"size", links}},
                             {{"name", "joint_angle_rad"}, {"size", joints}},
                             {{"name", "joint_rate_rad_s"}, {"size", joints}}});
  if (p.task.type == TaskType::point_navigation)
    layout.push_back({{"name", "target_in_head_frame_m"}, {"size", 2}});
  if (p.task.type == TaskType::delivery) {
    layout.push_back({{"name", "object_in_head_frame_m"}, {"size", 2}});
    layout.push_back({{"name", "object_heading_in_head_frame_cos_sin"}, {"size", 2}});
    layout.push_back({{"name", "zone_in_head_frame_m"}, {"size", 2}});
  }
  if (p.task.type == TaskType::ski) {
    layout.push_back({{"name", "target_in_head_frame_m"}, {"size", 2}});
    layout.push_back({{"name", "head_velocity_in_head_frame_m_s"}, {"size", 2}});
    layout.push_back({{"name", "terrain_normal_in_head_frame_xy"}, {"size", 2}});
  }
  return layout;
}

int observation_size(const Project& p) {
  int n = 0;
  for (const json& block : observation_layout(p)) n += block["size"].get<int>();
  return n;
}

}  // namespace squama
