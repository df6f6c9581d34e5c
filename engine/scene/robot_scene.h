// The robot seen from above at given link poses: one box per link (length x
// width, centred at the link origin), joints as dots at their parent anchor,
// each link's scale principal axis (link heading + design orientation) as a
// short arrow beside the centre, the world's obstacles, a ground grid, and
// optional overlays.
#pragma once

#include <string>
#include <vector>

#include "engine/model/link_pose.h"
#include "engine/model/project.h"
#include "engine/scene/scene.h"

namespace squama::scene {

struct ForceArrow {
  Vec2 at;     // world point, m
  Vec2 force;  // N
};

struct RobotOverlay {
  std::string title;
  std::vector<std::vector<Vec2>> traces;  // world polylines (paths), m
  std::vector<ForceArrow> forces;
  double metres_per_newton = 0.05;        // arrow length per unit force
  std::vector<Vec2> targets;              // world points, m
  double target_radius = 0.02;            // m
  bool link_labels = true;
  std::vector<LinkPose> objects;  // per [[world.object]] its frame's pose; empty: the initial poses
  std::vector<std::vector<Vec2>> object_traces;  // objects' paths, m (drawn in the object colour)
};

// `poses` holds one pose per link of `project` (same order); the design
// orientations are taken from project.design. The extent covers the robot,
// traces and targets with a margin.
Scene scene_from_poses(const Project& project, const std::vector<LinkPose>& poses,
                       const RobotOverlay& overlay = {});

// Spacing of the ground grid for a view `size` wide (1, 2 or 5 times a power of ten).
double grid_spacing(double size);

}  // namespace squama::scene
