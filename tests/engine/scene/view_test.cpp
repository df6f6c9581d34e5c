// scene/view: fitting a scene into a picture.
#include <catch2/catch.hpp>

#include "engine/scene/view.h"

using namespace squama;
using namespace squama::scene;

TEST_CASE("view: fit_view shows the whole extent centred with the margin") {
  Extent e{{-1, -0.5}, {1, 0.5}};
  View v = fit_view(e, 420, 100, 10);
  CHECK(v.to_pixel({-1, 0}).x == Approx(130));
  CHECK(v.to_pixel({1, 0}).x == Approx(290));
  CHECK(v.to_pixel({0, 0.5}).y == Approx(10));
  CHECK(v.to_pixel({0, -0.5}).y == Approx(90));
  Vec2 w = v.to_world({123, 45});
  v.zoom_at({123, 45}, 2.5);
  CHECK(norm(v.to_world({123, 45}) - w) < 1e-12);
}
