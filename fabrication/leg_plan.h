// How fabricate() builds a robot whose boards hang under one body on legs
// (every joint a hinge with a height below its parent: the ski robot), as
// numbers before any mesh. Metres, radians; the body's parts in its link
// frame (origin at the box centre, as simulated), each board's parts in its
// own frame with z = 0 at the chassis bottom.
//
// - Body: a tray (floor, walls, four corner bosses) closed by a lid, both
//   the link's box; the legs' flanges are screwed to the floor from inside.
// - Leg, one per joint: a flange under the body's floor, a slanted strut and
//   a cradle round the servo case, which stands upside down with its output
//   axis on the hinge, horn down. The case slides into the cradle from below
//   and a retainer plate, screwed to the cradle's corner bosses, holds it;
//   the horn turns inside the retainer's hole. The case's long side points
//   from the hinge toward the body's centre (+x when the hinge is under it).
// - Board, one per joint's child: the chassis plate with its scale slots
//   (chassis_layout.h) and a top cover over the scale flanges, screwed to it
//   at the corners; a boss on the cover at the hinge carries the horn, whose
//   screws come up through the cover from counterbores in its underside. The
//   horn face is the board's top (the link's height above the chassis
//   bottom), so the retainer's screw heads clear the turning cover.
#pragma once

#include <vector>

#include "engine/model/project.h"
#include "fabrication/chassis_params.h"
#include "fabrication/link_plan.h"

namespace squama::fab {

struct LegPlan {
  int joint = -1;
  Vec2 axis;             // the hinge, body frame
  double heading = 0.0;  // rad: the servo frame's +x (toward the case's far end), body frame
  double horn_face = 0;  // z: the horn's face = the board's top
  double case_top = 0;   // z of the case's top face (the horn side, facing down)
  double roof = 0;       // z of the pocket's ceiling (the case's bottom face plus clearance)
  double roof_top = 0;   // z: the cradle's top
  // Servo frame (lx16a.h, x along the case from the axis): the pocket, the
  // cradle's outside and the retainer's outline, and the corner bosses'
  // screw centres.
  std::vector<Vec2> pocket, cradle, retainer;
  std::vector<Vec2> retainer_screws;
  double retainer_thickness = 0.0;
  double horn_hole_radius = 0.0;  // the retainer's hole
  // Body frame: the flange under the floor (z from flange_bottom to the
  // body's bottom face) and its screws; the strut's rings at its two ends.
  std::vector<Vec2> flange, flange_screws;
  double flange_bottom = 0.0;
  std::vector<Vec2> strut_bottom, strut_top;  // rectangles at the cradle's centre and the flange's
  Vec2 cable_hole;                            // in the floor, beside the flange
};

struct BoardPlan {
  int link = -1;
  int joint = -1;          // the joint it hangs from
  LinkPlan plan;           // outline, corner screws, rings; z: chassis_top, bottom_top (cover), top
  Vec2 axis;               // the hinge, board frame
  double boss_radius = 0;  // the horn's seat on the cover
  double bottom_z = 0.0;   // the chassis bottom's z in the body frame at rest
};

struct BodyPlan {
  int link = -1;
  double floor = 0.0, wall = 0.0, lid = 0.0;  // thicknesses
  std::vector<Vec2> lid_screws;               // the corner bosses' centres
  double boss_radius = 0.0;
};

struct LeggedPlan {
  BodyPlan body;
  std::vector<LegPlan> legs;      // per project joint
  std::vector<BoardPlan> boards;  // per project joint (its child)
};

// True when the project hangs its links on legs (some joint has a height).
bool is_legged(const Project& project);

// Throws UserError naming the project file:line and field when the robot
// mixes legs with links side by side, a board drives further links, a joint
// hangs from another link than the body or a link is neither, a hinge stands above its parent
// or too close under it for the servo and cradle, two cradles overlap, a
// board is too thin for its chassis, cover and horn seat or its hinge lies off
// it, or the body is too small for its tray or a flange.
LeggedPlan plan_legged(const Project& project, const ChassisParams& params);

}  // namespace squama::fab
