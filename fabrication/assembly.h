// The assembled robot for the 3MF: every chassis plate, every scale in its
// slot and a servo envelope at every joint, placed at the robot's rest pose
// (root links at the origin, bodies side by side along y; joints at their
// rest angles). Meshes come out in millimetres with placements baked in.
#pragma once

#include <string>
#include <vector>

#include "engine/model/project.h"
#include "fabrication/chassis_layout.h"
#include "fabrication/mesh_io.h"

namespace squama::fab {

struct Pose2 {
  Vec2 position;        // m, world
  double heading = 0.0;  // rad
};

// Rest pose of every link: child = parent * T(parent_anchor) * R(rest_angle) * T(-child_anchor).
std::vector<Pose2> rest_link_poses(const Project& project);

struct AssemblyInput {
  const Project* project = nullptr;
  const std::vector<ChassisLayout>* layouts = nullptr;  // per link
  const std::vector<TriMesh>* chassis = nullptr;        // per link, metres, link frame
  const std::vector<TriMesh>* link_scale = nullptr;     // per link, its scale part, metres
  const TriMesh* servo = nullptr;                       // metres
  double scale_flange = 0.0;  // m, ChassisParams::scale_flange: the plug starts above it
};

// Parts named <link>_chassis, <link>_scale_<k> (printed) and servo_<joint>
// (bought; drawn, not printed).
std::vector<NamedMesh> assembly_meshes(const AssemblyInput& in);
bool is_bought_part(const std::string& assembly_name);

}  // namespace squama::fab
