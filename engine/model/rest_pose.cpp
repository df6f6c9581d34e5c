#include "engine/model/rest_pose.h"

#include "engine/model/topology.h"

namespace squama {

namespace {

// The initial entry that places body `body`: its own override or the default.
const BodyInitial& initial_of_body(const Project& p, const Topology& t, int body) {
  for (const BodyInitial& b : p.initial.bodies)
    if (b.link_index >= 0 && b.link_index < static_cast<int>(t.body_of_link.size()) &&
        t.body_of_link[b.link_index] == body)
      return b;
  return p.initial.all;
}

}  // namespace

std::vector<LinkPose> rest_poses(const Project& p) {
  Topology t = build_topology(p);
  std::vector<LinkPose> rel(p.links.size());
  // Poses relative to each body's root (parents come before children in t.order).
  for (int link : t.order) {
    for (int ji : t.child_joints[link]) {
      const Joint& j = p.joints[ji];
      const LinkPose& parent = rel[link];
      LinkPose& child = rel[j.child];
      child.theta = parent.theta + j.rest_angle;
      Vec2 o = parent.to_world(j.parent_anchor) - rotate(j.child_anchor, child.theta);
      child.x = o.x;
      child.y = o.y;
    }
  }
  std::vector<LinkPose> world(p.links.size());
  for (int body = 0; body < t.body_count(); ++body) {
    const BodyInitial& init = initial_of_body(p, t, body);
    int named = init.link_index >= 0 ? init.link_index : t.roots[body];
    const LinkPose& k = rel[named];
    double turn = init.heading - k.theta;
    for (size_t i = 0; i < p.links.size(); ++i) {
      if (t.body_of_link[i] != body) continue;
      Vec2 o = init.position + rotate(rel[i].origin() - k.origin(), turn);
      world[i] = {o.x, o.y, rel[i].theta + turn};
    }
  }
  return world;
}

}  // namespace squama
