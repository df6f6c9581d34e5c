// scene/friction_chart: the friction profiles drawn as polar charts.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/scene/friction_chart.h"
#include "engine/scene/palette.h"
#include "engine/util/angles.h"
#include "scale_library_fixture.h"

using namespace squama;
using namespace squama::scene;

namespace {


const Polyline* find_line(const Scene& s, Color c) {
  for (const auto& l : s.polylines)
    if (l.color == c && l.closed) return &l;
  return nullptr;
}

}  // namespace

TEST_CASE("friction_chart: raw profile points sit at mu_k along k*45deg + orientation") {
  const ScaleType& rear = test::shipped_scales().at("rearward");
  double d = deg_to_rad(30);
  Scene s = friction_chart_scene(rear, d);
  const Polyline* raw = find_line(s, palette::raw_profile);
  const Polyline* eff = find_line(s, palette::effective_profile);
  REQUIRE(raw);
  REQUIRE(eff);
  REQUIRE(raw->points.size() == 8);
  for (int k = 0; k < 8; ++k) {
    double angle = std::atan2(raw->points[k].y, raw->points[k].x);
    CHECK(std::abs(wrap_pi(angle - (k * kPi / 4 + d))) < 1e-12);
    CHECK(norm(raw->points[k]) == Approx(rear.mu[k]));
    CHECK(norm(eff->points[k]) <= norm(raw->points[k]) + 1e-12);  // effective never exceeds raw
  }
}

TEST_CASE("friction_chart: one chart per link, side by side") {
  Project p = test::shipped_project("three_link_square_rearward.toml");
  Scene all = friction_charts_scene(p, test::shipped_scales());
  Scene one = friction_charts_scene(p, test::shipped_scales(), 1);
  CHECK(all.boxes.empty());
  CHECK(all.extent.max.x - all.extent.min.x ==
        Approx(3 * (one.extent.max.x - one.extent.min.x)));
}
