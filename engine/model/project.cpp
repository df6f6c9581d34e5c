#include "engine/model/project.h"

#include "engine/model/enum_names.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace squama {

const char* task_type_name(TaskType t) { return name_of(task_type_names(), t); }

SimEngine resolved_engine(const SimulationSettings& sim) {
  if (sim.engine != SimEngine::automatic) return sim.engine;
  const bool kernel_can = sim.mode == SimMode::planar && sim.integrator == Integrator::implicit_euler;
  return kernel_can ? SimEngine::planar_kernel : SimEngine::simbody;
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

double Project::body_length() const {
  if (links.empty()) return 0.0;
  // Depth-first over the undirected link graph from the head (a forest: no cycles).
  std::vector<std::vector<int>> next(links.size());
  for (const Joint& j : joints)
    if (j.parent >= 0 && j.child >= 0) next[static_cast<size_t>(j.parent)].push_back(j.child),
                                        next[static_cast<size_t>(j.child)].push_back(j.parent);
  double best = 0.0;
  std::vector<std::pair<int, double>> stack = {{0, links[0].length}};
  std::vector<bool> seen(links.size(), false);
  seen[0] = true;
  while (!stack.empty()) {
    const auto [at, length] = stack.back();
    stack.pop_back();
    best = std::max(best, length);
    for (int n : next[static_cast<size_t>(at)])
      if (!seen[static_cast<size_t>(n)]) {
        seen[static_cast<size_t>(n)] = true;
        stack.emplace_back(n, length + links[static_cast<size_t>(n)].length);
      }
  }
  return best;
}

double Project::total_mass() const {
  double s = 0;
  for (const auto& l : links) s += l.mass;
  return s;
}

}  // namespace squama
