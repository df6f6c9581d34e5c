// The [world] section of a project file: obstacles, self-collision and the
// body-contact parameters (engine/model/world.h), with file:line errors.
// Private to engine/parsing (it takes the reader's TomlTable).
#pragma once

#include "engine/io/toml_table.h"
#include "engine/model/project.h"

namespace squama {

// Reads [world] into p.world; needs the links, joints and simulation read.
void read_world(TomlTable& root, Project& p);

// Throws a UserError when, at the rest pose of the initial state, a link
// overlaps an obstacle or another link it may touch (by more than 0.1 mm).
void check_world_start(const Project& p);

}  // namespace squama
