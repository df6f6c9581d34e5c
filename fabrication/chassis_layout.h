// Where a link's chassis plate gets its scale slots and servo mounts: a 2D
// layout in the link frame (metres, radians), computed before any mesh.
//
// Slots are keyed (fabrication/keyed_outline.h): the footprint plus clearance
// with both corners on the slot's +x side chamfered, so the scale's principal
// axis can only point along the slot's angle.
//
// Automatic fit: the slots form a grid whose rows and every slot are rotated
// by the link's orientation d about +z. Four grid phases (offsets of 0 or half
// a pitch along each grid axis) are tried; for each, a slot is kept only when
// its keyed outline lies entirely inside the plate shrunk by the edge margin
// and no closer than the keep-out radius to any mount centre. The phase keeping the most
// slots wins (ties: the first tried). A link left with no slot is a UserError.
#pragma once

#include <vector>

#include "engine/model/project.h"
#include "engine/scale/scale_type.h"
#include "fabrication/chassis_params.h"

namespace squama::fab {

struct Slot {
  Vec2 centre;         // m, link frame
  double angle = 0.0;  // rad, the slot's long (principal) axis from the link's +x
};

struct Mount {
  int joint = -1;
  Vec2 anchor;               // the joint anchor, m, link frame
  Vec2 centre;               // the anchor moved inside the plate by the mount inset
  std::vector<Vec2> holes;   // screw hole centres
};

struct ChassisLayout {
  int link = -1;
  double length = 0.0, width = 0.0, thickness = 0.0;  // plate, m
  double orientation = 0.0;                          // rad
  double slot_length = 0.0, slot_width = 0.0;        // m, footprint plus clearance
  double slot_chamfer = 0.0;                         // m, legs of the key chamfers
  std::vector<Slot> slots;
  std::vector<Mount> mounts;
  int grid_slots = 0;      // grid positions with their centre on the plate (chosen phase)
  int dropped_edge = 0;    // of those, not entirely inside the plate minus the margin
  int dropped_mount = 0;   // inside, but within a mount's keep-out radius
};

// Throws UserError (project file:line of the link) when a mount does not fit
// the plate or no slot fits, (the scale's file) when its footprint is too
// small for the key chamfers.
ChassisLayout layout_chassis(const Project& project, int link, double orientation,
                             const ScaleType& scale, const ChassisParams& params);

// The keyed outline of `slot` in the link frame (m), counter-clockwise, convex.
std::vector<Vec2> slot_outline(const ChassisLayout& layout, const Slot& slot);

}  // namespace squama::fab
