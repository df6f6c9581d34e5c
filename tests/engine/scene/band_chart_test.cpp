#include "engine/scene/band_chart.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "engine/scene/curves_scene.h"
#include "engine/scene/palette.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::scene;

TEST_CASE("band chart: each series a mean line over a shaded band of two triangles per segment") {
  const std::vector<BandSeries> series = {
      {"trust_region", {0, 1, 2, 3}, {1, 2, 3, 4}, {0.5, 0.5, 0.2, 0.1}},
      {"fixed_rl", {0, 2, 4}, {0, 1, 1.5}, {0, 0.3, 0.3}}};
  const Scene s = band_chart_scene(series, "control steps", "robot_i_nav");
  std::vector<const Polyline*> bands, means;
  size_t last_band = 0, first_mean = s.polylines.size();
  for (size_t k = 0; k < s.polylines.size(); ++k) {
    const Polyline& l = s.polylines[k];
    if (l.fill.a > 0) {
      bands.push_back(&l);
      last_band = k;
    } else if (l.points.size() >= 3 &&
               (l.color == palette::series(0) || l.color == palette::series(1))) {
      means.push_back(&l);
      first_mean = std::min(first_mean, k);
    }
  }
  CHECK(bands.size() == 3 + 2);  // one trapezoid per segment
  CHECK(means.size() == 2);
  CHECK(last_band < first_mean);  // the means are drawn over every band
  for (const Polyline* b : bands) {
    REQUIRE(b->points.size() == 4);
    CHECK(b->fill.a < 255);  // translucent, so bands can overlap
    for (Vec2 p : b->points) {
      CHECK(p.x >= -1e-12);
      CHECK(p.x <= kPlotWidth + 1e-12);
      CHECK(p.y >= -1e-12);
      CHECK(p.y <= kPlotHeight + 1e-12);
    }
  }
  CHECK(bands.front()->fill.r == palette::series(0).r);
  CHECK(bands.back()->fill.r == palette::series(1).r);
  auto has = [&](const std::string& text) {
    return std::any_of(s.labels.begin(), s.labels.end(),
                       [&](const Label& l) { return l.text == text; });
  };
  CHECK(has("trust_region"));
  CHECK(has("fixed_rl"));
  CHECK(has("control steps"));
  CHECK(has("robot_i_nav"));
}

TEST_CASE(
    "band chart: the axes cover every band, non-finite points are skipped, nothing to plot is an "
    "error") {
  const double nan = std::nan("");
  const Scene s = band_chart_scene({{"a", {0, 1, 2}, {1, nan, 1}, {0, 0, 5}}}, "x", "t");
  std::vector<const Polyline*> bands;
  for (const Polyline& l : s.polylines)
    if (l.fill.a > 0) bands.push_back(&l);
  REQUIRE(bands.size() == 1);  // one segment, from x = 0 to x = 2
  double top = 0;
  for (Vec2 p : bands[0]->points) top = std::max(top, p.y);
  CHECK(top <= kPlotHeight + 1e-12);  // 1 + 5 fits under the axes' top
  CHECK_THAT(test::error_of([] {
               band_chart_scene({{"a", {}, {}, {}}}, "x", "empty run");
             }),
             Catch::StartsWith("empty run: nothing to plot"));
}
