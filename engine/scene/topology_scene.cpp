#include "engine/scene/topology_scene.h"

#include <fmt/format.h>

#include <algorithm>

#include "engine/model/topology.h"
#include "engine/scene/palette.h"

namespace squama::scene {

namespace {

constexpr double kNodeRadius = 0.22;

// Places the subtree of `link` with depth `depth`; leaves take consecutive rows.
double place(const Project& p, const Topology& t, int link, int depth, double& next_row,
             std::vector<Vec2>& at) {
  double first = 0, last = 0;
  bool any = false;
  for (int j : t.child_joints[link]) {
    double row = place(p, t, p.joints[j].child, depth + 1, next_row, at);
    if (!any) first = row;
    last = row;
    any = true;
  }
  double row = any ? 0.5 * (first + last) : next_row++;
  at[link] = {static_cast<double>(depth), -row};
  return row;
}

}  // namespace

std::vector<Vec2> topology_layout(const Project& p) {
  Topology t = build_topology(p);
  std::vector<Vec2> at(p.links.size());
  double next_row = 0;
  for (int root : t.roots) {
    place(p, t, root, 0, next_row, at);
    next_row += 0.5;  // a gap between bodies
  }
  return at;
}

Scene topology_scene(const Project& p) {
  Topology t = build_topology(p);
  std::vector<Vec2> at = topology_layout(p);
  Scene s;
  s.title = fmt::format("{} links, {} joints, {} bodies", p.links.size(), p.joints.size(),
                        t.body_count());
  for (const Joint& j : p.joints) {
    Vec2 a = at[j.parent], b = at[j.child];
    s.polylines.push_back({{a, b}, palette::ink, 2.0f});
    Vec2 mid = 0.5 * (a + b);
    s.labels.push_back({mid + Vec2{0, 0.12}, j.name, palette::ink, Align::center, 13.0f});
    s.labels.push_back({mid - Vec2{0, 0.12}, fmt::format("servo {}", j.servo_id),
                        palette::faint_text, Align::center, 13.0f});
  }
  for (size_t i = 0; i < p.links.size(); ++i) {
    bool root = t.parent_joint[i] < 0;
    s.circles.push_back({at[i], kNodeRadius, palette::node_fill,
                         root ? palette::joint : palette::link_outline, root ? 3.0f : 1.5f});
    s.labels.push_back({at[i] - Vec2{0, kNodeRadius + 0.1}, p.links[i].name, palette::ink,
                        Align::center, 13.0f});
    s.labels.push_back({at[i] - Vec2{0, kNodeRadius + 0.24}, p.links[i].scale,
                        palette::faint_text, Align::center, 13.0f});
  }
  Extent e = bounds_of(s);
  s.extent = {e.min - Vec2{0.5, 0.3}, e.max + Vec2{0.5, 0.5}};
  s.labels.push_back({{0.5 * (s.extent.min.x + s.extent.max.x), s.extent.max.y - 0.15}, s.title,
                      palette::ink, Align::center, 14.0f});
  return s;
}

}  // namespace squama::scene
