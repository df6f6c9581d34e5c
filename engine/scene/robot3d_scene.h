// The robot in 3D, for contact mode where links lift and tilt: each link a
// shaded box (length x width x height) at its rigid transform with its scale
// axis on the top face, its shadow and the COM path on a ground grid, a
// friction arrow at every contact point and the task's targets on the
// ground. The camera orbits a sphere of 0.75 body lengths around the
// robot's centre of mass, so the view follows the robot at a constant scale
// while the grid stays fixed to the world.
#pragma once

#include <vector>

#include "engine/model/link_pose.h"
#include "engine/model/project.h"
#include "engine/scene/orbit_scene.h"
#include "engine/scene/robot_scene.h"

namespace squama::scene {

// The camera framing used by robot3d_scene (tests project points with it).
OrbitProjection robot3d_camera(const Project& project, const std::vector<LinkPose3>& bodies,
                               const OrbitCamera& camera);

// `bodies` holds one transform per link of `project`. Traces, force arrows
// and targets are drawn on the ground (z = 0).
Scene robot3d_scene(const Project& project, const std::vector<LinkPose3>& bodies,
                    const RobotOverlay& overlay, const OrbitCamera& camera = {});

// Planar poses as upright links resting on the ground (centres at half height).
std::vector<LinkPose3> upright_bodies(const Project& project, const std::vector<LinkPose>& poses);

// The eight-corner box of a link as a mesh (counter-clockwise from outside).
MeshPart link_box(const Link& link, const LinkPose3& pose, Color color);

}  // namespace squama::scene
