// The printed parts of one link's stack above its chassis, and the horn
// adapter of one joint (fabrication/link_plan.h has the geometry's rules).
// Meshes are solids in metres in the link frame, where they sit in the robot;
// the adapter in its child's frame.
//
// - bottom panel: the footprint from the chassis top up one panel thickness,
//   with a recess in its underside over the scale flanges, which it holds down;
// - body: a shell of body_wall around the weight bay (LinkPlan::cavity), open
//   through, closed by the panels; solid around the screws and the servo seats;
// - upper panel, top cover: the footprint, with the servo pocket (or a horn
//   hole where only the horn reaches them);
// every part has the stack screws' clearance holes and the servo pockets, and
// alignment rings on its top face that seat in counterbores in the underside
// of the part above.
#pragma once

#include <vector>

#include "engine/model/project.h"
#include "fabrication/chassis_layout.h"
#include "fabrication/link_plan.h"
#include "fabrication/tri_mesh.h"

namespace squama::fab {

// The footprint (outline and servo seats) extruded from z0 to z1, minus the
// keep-out disks.
TriMesh footprint_solid(const LinkPlan& plan, double z0, double z1, const ChassisParams& params);

TriMesh bottom_panel_mesh(const ChassisLayout& layout, const LinkPlan& plan,
                          const ChassisParams& params);
TriMesh body_mesh(const LinkPlan& plan, const ChassisParams& params);
TriMesh upper_panel_mesh(const LinkPlan& plan, const ChassisParams& params);
TriMesh top_cover_mesh(const LinkPlan& plan, const ChassisParams& params);

// Alignment (chassis_params.h): each part but the top cover carries a ring
// around every LinkPlan::rings screw on its top face, and each part but the
// chassis has a counterbore for them in its underside.
struct Seating {
  bool rings_on_top = false;
  bool counterbores = false;
};
inline constexpr Seating kBottomLayer{true, false};  // the chassis
inline constexpr Seating kMiddleLayer{true, true};
inline constexpr Seating kTopLayer{false, true};    // the top cover

// The rings standing on a top face at z1 (each reaching ring_height into the
// part too, so a union with it shares no face), without their screw bores.
TriMesh alignment_rings(const LinkPlan& plan, double z1, const ChassisParams& params);

// The bottom panel's shape from z.chassis_top to z.bottom_top, seated as
// asked: a board on a leg (leg_plan.h) has it as its top cover.
TriMesh flange_cover_mesh(const ChassisLayout& layout, const LinkPlan& plan, Seating seating,
                          const ChassisParams& params);

// A stack part from z0 to z1: `solid` with its rings and counterbores, minus
// `cut` (disjoint from both) and the stack screw holes of `hole_diameter`
// through the part and its rings.
TriMesh stack_part(const LinkPlan& plan, TriMesh solid, TriMesh cut, double z0, double z1,
                   Seating seating, double hole_diameter, const ChassisParams& params);

// Servo cap `k` of a link (LinkPlan::caps), in the link frame: on the top
// cover, clamped by its stack screws.
TriMesh servo_cap_mesh(const LinkPlan& plan, int k, const ChassisParams& params);

// The adapter screwed to joint `joint`'s horn and clamped by the child's
// stack screws nearest the joint: a plate on the horn face, held above the
// child's top cover by printed spacer tubes on those screws (none when the horn
// face is level with the top); in the child's frame.
TriMesh horn_adapter_mesh(const Project& project, const RobotPlan& plan, int joint,
                          const ChassisParams& params);
std::vector<TriMesh> adapter_spacers(const Project& project, const RobotPlan& plan, int joint,
                                     const ChassisParams& params);

// The servo case (without horn) as seated: the obstacle a sweep test checks.
TriMesh seated_servo_case(const ServoSeat& seat, const StackLevels& z);

}  // namespace squama::fab
