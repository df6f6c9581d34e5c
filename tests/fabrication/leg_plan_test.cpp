// Robots on legs as planned (fabrication/leg_plan.h), and the ones that
// cannot be built: each a user error naming the project file, line and field.
#include "fabrication/leg_plan.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "engine/parsing/project_reader.h"
#include "fabrication/ski_robot.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

using test_ski::Ski;

TEST_CASE(
    "leg plan: the ski robot's legs reach from the body's floor to its boards, servo axes on the "
    "hinges") {
  const Ski s;
  const LeggedPlan plan = plan_legged(s.project, s.params);
  REQUIRE(plan.legs.size() == 2);
  REQUIRE(plan.boards.size() == 2);
  CHECK(plan.body.link == 0);
  const double bottom = -0.5 * s.project.links[0].height;
  for (const LegPlan& leg : plan.legs) {
    const Joint& j = s.project.joints[leg.joint];
    CHECK(leg.axis == j.parent_anchor);
    // The board's top (a 10 mm board centred on the hinge) is the horn's face.
    CHECK(leg.horn_face == Approx(j.parent_anchor_z + 0.005));
    CHECK(leg.roof_top < leg.flange_bottom);
    CHECK(leg.flange_bottom < bottom);
    // The case's long side points toward the body's centre.
    CHECK(-std::cos(leg.heading) * j.parent_anchor.x - std::sin(leg.heading) * j.parent_anchor.y >
          0);
  }
  for (const BoardPlan& b : plan.boards) {
    CHECK(b.plan.z.horn_top == Approx(s.project.links[b.link].height));
    CHECK(b.plan.screws.size() == 4);
  }
}

TEST_CASE(
    "leg plan: robots the legs cannot be built for are user errors naming the file, line and "
    "field") {
  const Ski s;
  const std::string file = s.project.source_file;
  {
    Project p = s.project;
    p.joints[0].parent_anchor_z = -0.06;  // the servo alone is 39 mm
    CHECK_THAT(test::error_of([&] { plan_legged(p, s.params); }),
               Catch::Contains(file + ":" + std::to_string(p.joints[0].line)) &&
                   Catch::Contains("joint 'hip_left'.parent_anchor") && Catch::Contains("need"));
  }
  {
    Project p = s.project;
    p.joints[1].parent_anchor_z = 0.0;
    CHECK_THAT(test::error_of([&] { plan_legged(p, s.params); }),
               Catch::Contains("joint 'hip_right'.parent_anchor") && Catch::Contains("not both"));
  }
  {
    Project p = s.project;
    p.links[1].height = 0.006;
    CHECK_THAT(test::error_of([&] { plan_legged(p, s.params); }),
               Catch::Contains(file + ":" + std::to_string(p.links[1].line)) &&
                   Catch::Contains("link 'ski_left'.height") && Catch::Contains("too thin"));
  }
  {
    Project p = s.project;
    p.joints[1].parent_anchor = {0.0, 0.06};  // its cradle over the left one's
    CHECK_THAT(test::error_of([&] { plan_legged(p, s.params); }),
               Catch::Contains("joint 'hip_right'.parent_anchor") &&
                   Catch::Contains("overlap joint 'hip_left'"));
  }
  {
    Project p = s.project;
    p.joints[1].child_anchor = {0.115, 0.0};  // at the board's tip
    CHECK_THAT(test::error_of([&] { plan_legged(p, s.params); }),
               Catch::Contains("joint 'hip_right'.child_anchor") && Catch::Contains("horn's seat"));
  }
}
