#include "engine/scene/robot_scene.h"

#include <algorithm>
#include <cmath>

#include "engine/model/maze_route.h"
#include "engine/model/rest_pose.h"
#include "engine/scene/palette.h"
#include "engine/scene/ticks.h"
#include "engine/util/check.h"

namespace squama::scene {

namespace {

void add_grid(Scene& s, const Extent& e) {
  double step = grid_spacing(std::max(e.max.x - e.min.x, e.max.y - e.min.y));
  for (double x = std::ceil(e.min.x / step) * step; x <= e.max.x; x += step)
    s.polylines.push_back({{{x, e.min.y}, {x, e.max.y}}, palette::grid, 1.0f});
  for (double y = std::ceil(e.min.y / step) * step; y <= e.max.y; y += step)
    s.polylines.push_back({{{e.min.x, y}, {e.max.x, y}}, palette::grid, 1.0f});
}

}  // namespace

double grid_spacing(double size) {
  return nice_step(size / 8.0);
}

Scene scene_from_poses(const Project& p, const std::vector<LinkPose>& poses,
                       const RobotOverlay& overlay) {
  SQUAMA_ASSERT(poses.size() == p.links.size(), "one pose per link");
  Scene s;
  s.title = overlay.title;
  // Obstacles first: links draw over them.
  for (const Obstacle& o : static_obstacles(p.world)) {
    if (o.shape == ObstacleShape::box)
      s.boxes.push_back({o.center,
                         o.angle,
                         {0.5 * o.size.x, 0.5 * o.size.y},
                         palette::obstacle_fill,
                         palette::obstacle_outline});
    else
      s.polylines.push_back({{o.from, o.to}, palette::obstacle_outline, 3.0f});
  }
  // A maze's route ('S' to 'E' through the waypoints), under the robot.
  if (const std::optional<MazeRoute> route = project_route(p)) {
    std::vector<Vec2> line{route->start};
    line.insert(line.end(), route->waypoints.begin(), route->waypoints.end());
    s.polylines.push_back({line, palette::route, 1.5f});
    const double r = 0.06 * route->spacing;
    for (Vec2 w : route->waypoints) s.circles.push_back({w, r, palette::route, palette::route, 1.0f});
    s.labels.push_back({route->start, "S", palette::route, Align::center, 15.0f});
    s.labels.push_back({line.back(), "E", palette::route, Align::center, 15.0f});
  }
  // A delivery task's zone, placed from the head's initial pose.
  if (p.task.type == TaskType::delivery && !p.links.empty()) {
    const Vec2 zone = rest_poses(p)[0].to_world(p.task.delivery.zone);
    s.circles.push_back({zone, p.task.delivery.zone_radius, {0, 0, 0, 0}, palette::target, 2.0f});
    s.labels.push_back({zone, "zone", palette::target, Align::center, 13.0f});
  }
  // A ski task's target and stop radius, placed from the head's initial pose.
  if (p.task.type == TaskType::ski && !p.links.empty()) {
    const Vec2 target = rest_poses(p)[0].to_world(p.task.ski.target);
    s.circles.push_back({target, p.task.ski.stop_radius, {0, 0, 0, 0}, palette::target, 2.0f});
    s.labels.push_back({target, "stop", palette::target, Align::center, 13.0f});
  }
  const std::vector<WorldObject>& objects = p.world.objects;
  for (size_t k = 0; k < objects.size(); ++k) {
    const WorldObject& o = objects[k];
    const LinkPose q = overlay.objects.size() == objects.size()
                           ? overlay.objects[k]
                           : LinkPose{o.position.x, o.position.y, o.heading};
    for (const ObjectPart& part : o.parts) {
      const Vec2 c = q.to_world(part.center);
      const double theta = q.theta + part.angle;
      if (part.shape == PartShape::box) {
        s.boxes.push_back({c,
                           theta,
                           {0.5 * part.size.x, 0.5 * part.size.y},
                           palette::object_fill,
                           palette::object_outline});
      } else {
        const Vec2 half = rotate({0.5 * part.length, 0.0}, theta);
        s.boxes.push_back({c,
                           theta,
                           {0.5 * part.length, part.radius},
                           palette::object_fill,
                           palette::object_fill,
                           0.0f});
        for (Vec2 end : {c - half, c + half})
          s.circles.push_back(
              {end, part.radius, palette::object_fill, palette::object_outline, 1.5f});
      }
    }
  }
  for (size_t i = 0; i < p.links.size(); ++i) {
    const Link& l = p.links[i];
    const LinkPose& q = poses[i];
    s.boxes.push_back({q.origin(),
                       q.theta,
                       {0.5 * l.length, 0.5 * l.width},
                       palette::link_fill,
                       palette::link_outline});
    double d = i < p.design.orientation.size() ? p.design.orientation[i] : 0.0;
    Vec2 mid = q.to_world({0.25 * l.length, 0.0});
    Vec2 half = 0.15 * l.length * Vec2{std::cos(q.theta + d), std::sin(q.theta + d)};
    s.arrows.push_back({mid - half, mid + half, palette::scale_axis, 2.0f, 7.0f});
    if (overlay.link_labels)
      s.labels.push_back({q.to_world({0.0, 0.5 * l.width + 0.4 * l.width}), l.name, palette::ink,
                          Align::center, 13.0f});
  }
  for (const Joint& j : p.joints) {
    double r = 0.3 * std::min(p.links[j.parent].width, p.links[j.child].width);
    s.circles.push_back({poses[j.parent].to_world(j.parent_anchor), r, palette::joint,
                         palette::link_outline, 1.0f});
  }
  for (const auto& trace : overlay.traces)
    if (trace.size() > 1) s.polylines.push_back({trace, palette::trace, 1.5f});
  for (const auto& trace : overlay.object_traces)
    if (trace.size() > 1) s.polylines.push_back({trace, palette::object_outline, 2.0f});
  for (const ForceArrow& f : overlay.forces)
    s.arrows.push_back({f.at, f.at + overlay.metres_per_newton * f.force, palette::force});
  for (Vec2 t : overlay.targets)
    s.circles.push_back({t, overlay.target_radius, {0, 0, 0, 0}, palette::target, 2.0f});

  Extent e = bounds_of(s);
  double size = std::max({e.max.x - e.min.x, e.max.y - e.min.y, 0.05});
  Vec2 centre{0.5 * (e.min.x + e.max.x), 0.5 * (e.min.y + e.max.y)};
  double half = 0.5 * size * 1.2;
  s.extent = {centre - Vec2{half, half}, centre + Vec2{half, half}};
  Scene grid;
  add_grid(grid, s.extent);
  s.polylines.insert(s.polylines.begin(), grid.polylines.begin(), grid.polylines.end());
  if (!s.title.empty())
    s.labels.push_back({{s.extent.min.x + 0.03 * 2 * half, s.extent.max.y - 0.03 * 2 * half},
                        s.title,
                        palette::ink,
                        Align::left,
                        14.0f});
  return s;
}

}  // namespace squama::scene
