#include "engine/model/project.h"

namespace squama {

const char* task_type_name(TaskType t) {
  switch (t) {
    case TaskType::none: return "none";
    case TaskType::open_loop: return "open_loop";
    case TaskType::point_navigation: return "point_navigation";
  }
  return "none";
}

int Project::link_index(const std::string& n) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int Project::joint_index(const std::string& n) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

double Project::total_length() const {
  double s = 0;
  for (const auto& l : links) s += l.length;
  return s;
}

double Project::total_mass() const {
  double s = 0;
  for (const auto& l : links) s += l.mass;
  return s;
}

}  // namespace squama
