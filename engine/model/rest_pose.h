// The robot's rest pose: every joint at its rest angle, each body placed by
// its initial state ([initial] / [[initial.body]]: the named link, or the
// body's root link, at the given position and heading).
//
// Within a body, child heading = parent heading + rest_angle and
// child origin = parent origin + R(parent) parent_anchor - R(child) child_anchor.
#pragma once

#include <vector>

#include "engine/model/link_pose.h"
#include "engine/model/project.h"

namespace squama {

// One pose per link, in link order. Throws UserError when the joints do not
// form a valid forest (see build_topology).
std::vector<LinkPose> rest_poses(const Project& project);

}  // namespace squama
