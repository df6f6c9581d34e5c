#include "engine/edit/project_edit.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "engine/util/angles.h"
#include "engine/util/check.h"

namespace squama::edit {

namespace {

void check_link(const Project& p, int link) {
  SQUAMA_ASSERT(link >= 0 && link < static_cast<int>(p.links.size()), "link index in range");
}

template <class Taken>
std::string free_name(const std::string& stem, Taken taken) {
  for (int n = 1;; ++n) {
    std::string name = fmt::format("{}{}", stem, n);
    if (!taken(name)) return name;
  }
}

}  // namespace

int add_link(Project& p, const std::string& scale, int attach_to) {
  Link l = p.links.empty() ? Link{} : p.links.back();
  l.name = free_name("link", [&](const std::string& n) { return p.link_index(n) >= 0; });
  l.scale = scale;
  l.standalone = false;
  l.line = 0;
  p.links.push_back(l);
  p.design.orientation.resize(p.links.size() - 1, 0.0);
  p.design.frozen.resize(p.links.size() - 1, false);
  p.design.orientation.push_back(0.0);
  p.design.frozen.push_back(false);
  int index = static_cast<int>(p.links.size()) - 1;
  if (attach_to >= 0) add_joint(p, attach_to, index);
  return index;
}

void remove_link(Project& p, int link) {
  check_link(p, link);
  for (int j = static_cast<int>(p.joints.size()) - 1; j >= 0; --j)
    if (p.joints[j].parent == link || p.joints[j].child == link) remove_joint(p, j);
  for (Joint& j : p.joints) {
    if (j.parent > link) --j.parent;
    if (j.child > link) --j.child;
  }
  auto& bodies = p.initial.bodies;
  bodies.erase(std::remove_if(bodies.begin(), bodies.end(),
                              [&](const BodyInitial& b) { return b.link_index == link; }),
               bodies.end());
  for (BodyInitial& b : bodies)
    if (b.link_index > link) --b.link_index;
  if (link < static_cast<int>(p.design.orientation.size()))
    p.design.orientation.erase(p.design.orientation.begin() + link);
  if (link < static_cast<int>(p.design.frozen.size()))
    p.design.frozen.erase(p.design.frozen.begin() + link);
  p.links.erase(p.links.begin() + link);
}

int add_joint(Project& p, int parent, int child) {
  check_link(p, parent);
  check_link(p, child);
  Joint j;
  j.name = free_name("joint", [&](const std::string& n) { return p.joint_index(n) >= 0; });
  j.parent = parent;
  j.child = child;
  j.parent_anchor = {-0.5 * p.links[parent].length, 0.0};
  j.child_anchor = {0.5 * p.links[child].length, 0.0};
  std::set<int> used;
  for (const Joint& other : p.joints) used.insert(other.servo_id);
  j.servo_id = 1;
  while (used.count(j.servo_id)) ++j.servo_id;
  p.joints.push_back(j);
  return static_cast<int>(p.joints.size()) - 1;
}

void remove_joint(Project& p, int joint) {
  SQUAMA_ASSERT(joint >= 0 && joint < static_cast<int>(p.joints.size()), "joint index in range");
  auto& gait = p.task.gait;
  gait.erase(std::remove_if(gait.begin(), gait.end(),
                            [&](const GaitWave& w) { return w.joint == joint; }),
             gait.end());
  for (GaitWave& w : gait)
    if (w.joint > joint) --w.joint;
  p.joints.erase(p.joints.begin() + joint);
}

void rename_link(Project& p, int link, const std::string& name) {
  check_link(p, link);
  for (BodyInitial& b : p.initial.bodies)
    if (b.link_index == link) b.link = name;
  p.links[link].name = name;
}

void set_orientation(Project& p, int link, double radians) {
  check_link(p, link);
  p.design.orientation.resize(p.links.size(), 0.0);
  p.design.orientation[link] = wrap_two_pi(radians);
}

void set_scale(Project& p, int link, const std::string& scale, const ScaleLibrary& scales) {
  check_link(p, link);
  p.links[link].scale = scales.at(scale).id;
}

}  // namespace squama::edit
