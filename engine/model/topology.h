// The link/joint graph of a project: a forest of bodies, each a tree rooted at
// its first link in file order, joints pointing parent -> child.
#pragma once

#include <vector>

#include "engine/model/project.h"

namespace squama {

struct Topology {
  std::vector<int> parent_joint;  // per link: the joint whose child it is, -1 for a root
  std::vector<std::vector<int>> child_joints;  // per link
  std::vector<int> body_of_link;  // per link: body index
  std::vector<int> roots;         // per body: root link
  std::vector<int> order;         // links, parents before children (body by body)
  int body_count() const { return static_cast<int>(roots.size()); }
};

// Builds and validates the graph: unknown or repeated links, a link with two
// parents, cycles, links connected to nothing (unless standalone, or the
// project has no joints at all). Throws UserError naming file:line.
Topology build_topology(const Project& project);

// Planar degrees of freedom: 3 per body plus one per joint.
int planar_dofs(const Topology& topology, const Project& project);

}  // namespace squama
