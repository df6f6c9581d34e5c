// scene/ticks: axis ticks at round steps.
#include <catch2/catch.hpp>

#include <cmath>
#include "engine/parsing/project_reader.h"
#include "engine/io/trajectory.h"
#include "engine/model/rest_pose.h"
#include "engine/scene/curves_scene.h"
#include "engine/scene/friction_chart.h"
#include "engine/scene/palette.h"
#include "engine/scene/robot_scene.h"
#include "engine/scene/ticks.h"
#include "engine/scene/topology_scene.h"
#include "engine/scene/view.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::scene;

TEST_CASE("ticks: round steps that cover the range") {
  CHECK(nice_step(0.3) == Approx(0.5));
  CHECK(nice_step(7) == Approx(10));
  auto t = nice_ticks(0.13, 9.7, 5);
  CHECK(t.front() <= 0.13);
  CHECK(t.back() >= 9.7);
  CHECK(tick_label(0.25, 0.05) == "0.25");
}
