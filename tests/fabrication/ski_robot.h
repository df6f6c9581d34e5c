// The shipped ski robot (projects/ski.toml) and its legged plan, as the leg
// tests read it.
#pragma once

#include "engine/parsing/project_reader.h"
#include "fabrication/leg_plan.h"
#include "test_paths.h"

namespace squama::fab::test_ski {

struct Ski {
  ScaleLibrary scales = ScaleLibrary::load(test::source_dir() / "scales");
  Project project = read_project(test::project_path("ski.toml").string(), scales);
  ChassisParams params;
  LeggedPlan plan = plan_legged(project, params);
  const Link& body() const { return project.links[plan.body.link]; }
};

}  // namespace squama::fab::test_ski
