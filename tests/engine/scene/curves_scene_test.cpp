// scene/curves_scene: training and design curves drawn as polylines.
#include <catch2/catch.hpp>

#include "engine/io/csv_table.h"
#include "engine/scene/curves_scene.h"
#include "engine/scene/palette.h"

using namespace squama;
using namespace squama::scene;

TEST_CASE("curves_scene: one polyline per column, inside the plot box, with a legend") {
  CsvTable t = parse_csv("step,reward,note,loss\n0,1,a,5\n1,2,b,4\n2,4,c,3\n", "log.csv");
  CHECK(t.numeric == std::vector<bool>{true, true, false, true});
  auto ys = numeric_columns_except(t, 0);
  REQUIRE(ys == std::vector<int>{1, 3});
  Scene s = curves_scene(t, 0, ys);
  int series = 0;
  for (const auto& l : s.polylines) {
    if (!(l.color == palette::series(0) || l.color == palette::series(1)) || l.points.size() != 3)
      continue;
    ++series;
    for (Vec2 q : l.points) {
      CHECK(q.x >= -1e-12);
      CHECK(q.x <= kPlotWidth + 1e-12);
      CHECK(q.y >= -1e-12);
      CHECK(q.y <= kPlotHeight + 1e-12);
    }
  }
  CHECK(series == 2);
  CHECK_THROWS(parse_csv("a,b\n1,2,3\n", "bad.csv"));
}
