// scene/histogram_scene: the robustness histogram, bars in proportion to
// their counts and a labelled line per marker.
#include "engine/scene/histogram_scene.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/scene/palette.h"
#include "engine/util/user_error.h"

using namespace squama;
using namespace squama::scene;

TEST_CASE(
    "histogram scene: bars as tall as their counts, markers as labelled lines, non-finite values "
    "skipped") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Bins of [1, 3] in thirds: two values, one, three.
  const Scene s = histogram_scene({1.0, 1.2, 2.0, nan, 2.9, 3.0, 3.0}, 3, {{"nominal", 2.5}},
                                  "rotation (deg)", "robustness");
  std::vector<Box> bars;
  for (const Box& b : s.boxes)
    if (b.fill == palette::series(0)) bars.push_back(b);
  REQUIRE(bars.size() == 3);
  std::sort(bars.begin(), bars.end(),
            [](const Box& a, const Box& b) { return a.center.x < b.center.x; });
  const double unit = bars[1].half_extent.y;  // one value
  CHECK(bars[0].half_extent.y == Approx(2 * unit));
  CHECK(bars[2].half_extent.y == Approx(3 * unit));
  CHECK(bars[0].half_extent.x == Approx(bars[2].half_extent.x));  // equal widths
  int marker_lines = 0;
  for (const Polyline& l : s.polylines) marker_lines += l.color == palette::series(1);
  CHECK(marker_lines == 1);
  bool labelled = false;
  for (const Label& l : s.labels) labelled = labelled || l.text == "nominal 2.5";
  CHECK(labelled);
}

TEST_CASE("histogram scene: nothing finite to plot is a user error naming the chart") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(histogram_scene({nan, nan}, 10, {}, "x", "robustness of P"), UserError);
  CHECK_THROWS_WITH(histogram_scene({}, 10, {}, "x", "robustness of P"),
                    Catch::Contains("robustness of P"));
}
