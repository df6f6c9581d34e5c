// The link/joint graph as a picture: each body a tree laid out left to right
// (root at the left, depth along +x, siblings stacked along -y), links as
// labelled nodes, joints as edges labelled with name and servo id; bodies
// stacked below each other. Units: one node spacing = 1.
#pragma once

#include "engine/model/project.h"
#include "engine/scene/scene.h"

namespace squama::scene {

// Node centre of every link, in link order (what topology_scene draws).
std::vector<Vec2> topology_layout(const Project& project);

// Throws UserError when the joints do not form a valid forest.
Scene topology_scene(const Project& project);

}  // namespace squama::scene
