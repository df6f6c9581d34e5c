// A round dial for one angle: drag the needle (0 deg = +x, counter-clockwise
// positive, like the link frame seen from above). Values snap to 0.1 deg so
// they save exactly (engine/parsing/project_writer.h).
#pragma once

namespace squama::gui {

// Returns true when the angle changed. `radians` is kept in [0, 2pi).
bool orientation_dial(const char* id, double* radians, float radius = 14.0f);

}  // namespace squama::gui
