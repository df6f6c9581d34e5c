// The printed parts of a robot on legs (leg_plan.h has the rules) as solids
// in metres: the body's tray and lid and each leg and retainer in the body
// frame, each board's chassis and top cover in its own frame (z = 0 at the
// chassis bottom).
#pragma once

#include "engine/model/project.h"
#include "fabrication/chassis_layout.h"
#include "fabrication/chassis_params.h"
#include "fabrication/leg_plan.h"
#include "fabrication/tri_mesh.h"

namespace squama::fab {

TriMesh body_tray_mesh(const Link& body, const LeggedPlan& plan, const ChassisParams& params);
TriMesh body_lid_mesh(const Link& body, const LeggedPlan& plan, const ChassisParams& params);
TriMesh leg_mesh(const Link& body, const LegPlan& leg, const ChassisParams& params);
TriMesh retainer_mesh(const LegPlan& leg, const ChassisParams& params);
TriMesh board_cover_mesh(const ChassisLayout& layout, const BoardPlan& board,
                         const ChassisParams& params);

// The servo case (without horn) as seated upside down in the leg's cradle,
// and its horn (body frame): what the tests check the parts against.
TriMesh legged_servo_case(const LegPlan& leg);
TriMesh legged_horn(const LegPlan& leg);

// The servo mesh (servo frame, lx16a.h) placed upside down in the cradle.
TriMesh seated_upside_down(const TriMesh& servo, const LegPlan& leg);

}  // namespace squama::fab
