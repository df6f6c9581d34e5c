// scene/grid_heatmap: the dense grid's picture (squama grid), a cell per
// design in the slice through the best, coloured by score.
#include "engine/scene/grid_heatmap.h"

#include <catch2/catch.hpp>

#include <limits>

#include "engine/util/angles.h"
#include "engine/util/user_error.h"

using namespace squama;
using namespace squama::scene;

namespace {

Project three_links() {
  Project p;
  p.name = "grid";
  p.source_file = "grid.toml";
  for (const char* n : {"head", "mid", "tail"}) {
    Link l;
    l.name = n;
    p.links.push_back(l);
  }
  return p;
}

bool same(Color a, Color b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

}  // namespace

TEST_CASE(
    "grid heatmap: one cell per design in the slice through the best, low light, high dark, "
    "diverged grey, the best circled") {
  const Project p = three_links();
  const double step = deg_to_rad(180.0), nan = std::numeric_limits<double>::quiet_NaN();
  // Two values per link; the tail's second value is off the best's slice.
  std::vector<std::vector<double>> designs;
  std::vector<double> scores;
  for (double tail : {0.0, step})
    for (double mid : {0.0, step})
      for (double head : {0.0, step}) {
        designs.push_back({head, mid, tail});
        scores.push_back(tail > 0 ? 100.0 : head + 2 * mid);
      }
  scores[1] = nan;      // head 180, mid 0: diverged
  const long best = 3;  // head 180, mid 180: 3 pi, the highest in the slice
  const Scene s = grid_heatmap_scene(p, designs, scores, best, step, "rotation");
  std::vector<Box> cells;
  for (const Box& b : s.boxes)
    if (b.half_extent.x > 0.1) cells.push_back(b);   // the colour key's boxes are 0.03 wide
  REQUIRE(cells.size() == 4);                        // the tail's 180 deg half is not drawn
  CHECK(same(cells[0].fill, {255, 247, 188, 255}));  // score 0, the lowest
  CHECK(same(cells[1].fill, {160, 160, 160, 255}));  // diverged
  CHECK(same(cells[3].fill, {12, 44, 132, 255}));    // the best
  CHECK_FALSE(same(cells[2].fill, cells[0].fill));   // 2 pi: between
  CHECK_FALSE(same(cells[2].fill, cells[3].fill));
  REQUIRE(s.circles.size() == 1);
  CHECK(s.circles[0].center.x == Approx(cells[3].center.x));
  CHECK(s.circles[0].center.y == Approx(cells[3].center.y));
  CHECK(s.title.find("head x mid (other links at the best)") != std::string::npos);
}

TEST_CASE("grid heatmap: no scores is a user error naming the project file") {
  CHECK_THROWS_WITH(grid_heatmap_scene(three_links(), {}, {}, -1, 0.1, "rotation"),
                    Catch::Contains("grid.toml"));
}
