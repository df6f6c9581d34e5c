#include "engine/model/topology.h"

#include <fmt/format.h>

#include "engine/util/user_error.h"

namespace squama {

Topology build_topology(const Project& p) {
  const int n = static_cast<int>(p.links.size());
  Topology t;
  t.parent_joint.assign(n, -1);
  t.child_joints.assign(n, {});
  t.body_of_link.assign(n, -1);
  for (size_t j = 0; j < p.joints.size(); ++j) {
    const Joint& jt = p.joints[j];
    std::string field = fmt::format("joint[{}] ({})", j + 1, jt.name);
    if (jt.parent == jt.child)
      throw_user_error(p.source_file, jt.line, field,
                       fmt::format("connects link '{}' to itself", p.links[jt.parent].name));
    if (t.parent_joint[jt.child] >= 0) {
      const Joint& other = p.joints[t.parent_joint[jt.child]];
      throw_user_error(
          p.source_file, jt.line, field + ".child",
          fmt::format("link '{}' already has parent joint '{}' (line {}); joints must form a "
                      "tree: each link has at most one parent",
                      p.links[jt.child].name, other.name, other.line));
    }
    t.parent_joint[jt.child] = static_cast<int>(j);
    t.child_joints[jt.parent].push_back(static_cast<int>(j));
  }
  // Roots in file order; walk each tree.
  for (int i = 0; i < n; ++i) {
    if (t.parent_joint[i] >= 0) continue;
    int body = static_cast<int>(t.roots.size());
    t.roots.push_back(i);
    std::vector<int> stack{i};
    while (!stack.empty()) {
      int l = stack.back();
      stack.pop_back();
      t.body_of_link[l] = body;
      t.order.push_back(l);
      for (auto it = t.child_joints[l].rbegin(); it != t.child_joints[l].rend(); ++it)
        stack.push_back(p.joints[*it].child);
    }
  }
  for (int i = 0; i < n; ++i) {
    if (t.body_of_link[i] < 0) {
      // Every link has a parent but was never reached from a root: a cycle.
      std::string cycle = p.links[i].name;
      int l = i;
      for (int steps = 0; steps < n; ++steps) {
        l = p.joints[t.parent_joint[l]].parent;
        cycle = p.links[l].name + " -> " + cycle;
        if (l == i) break;
      }
      const Joint& jt = p.joints[t.parent_joint[i]];
      throw_user_error(p.source_file, jt.line, fmt::format("joint '{}'", jt.name),
                       fmt::format("joints form a cycle ({}); joints must form a tree", cycle));
    }
  }
  if (!p.joints.empty()) {
    for (int i = 0; i < n; ++i) {
      const Link& l = p.links[i];
      if (t.parent_joint[i] < 0 && t.child_joints[i].empty() && !l.standalone)
        throw_user_error(p.source_file, l.line, fmt::format("link[{}] ({})", i + 1, l.name),
                         "is connected to nothing: add a joint to it, or set standalone = true "
                         "to simulate it as a separate body");
    }
  }
  return t;
}

int planar_dofs(const Topology& t, const Project& p) {
  return 3 * t.body_count() + static_cast<int>(p.joints.size());
}

}  // namespace squama
