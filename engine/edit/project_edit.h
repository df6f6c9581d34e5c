// Edits of a Project that keep its cross-references consistent (what the GUI
// editor calls; testable without a screen). Links and joints refer to each
// other by index, so removing one renumbers the rest; the design vectors stay
// one entry per link. Plain field edits (sizes, masses, gains) are direct
// member writes; validation (engine/edit/project_validation.h) judges them.
#pragma once

#include <string>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"

namespace squama::edit {

// Appends a link named "link<N>" (first free N) with the size, mass and scale
// of the last link (defaults when there is none), orientation 0, not frozen.
// When attach_to >= 0 it also adds a joint from link `attach_to` to the new
// link (see add_joint). Returns the new link's index.
int add_link(Project& project, const std::string& scale, int attach_to = -1);

// Removes a link, every joint touching it (and their gait entries), its
// design entries and its [[initial.body]] entry; renumbers the rest.
void remove_link(Project& project, int link);

// Adds joint "joint<N>" parent -> child with the reader's default anchors
// (rear end of the parent, front end of the child), rest angle 0 and the
// smallest free servo id >= 1. Returns its index.
int add_joint(Project& project, int parent, int child);

// Removes a joint and its gait entries; renumbers the rest.
void remove_joint(Project& project, int joint);

// Renames a link and the [[initial.body]] entries that name it.
void rename_link(Project& project, int link, const std::string& name);

// Sets a link's design orientation, wrapped to [0, 2pi).
void set_orientation(Project& project, int link, double radians);

// Sets a link's scale type; UserError (with did-you-mean) for an unknown id.
void set_scale(Project& project, int link, const std::string& scale, const ScaleLibrary& scales);

}  // namespace squama::edit
