// A histogram of values (robustness trials): equal-width bins as bars, with
// labelled vertical markers (the nominal design, the mean). Chart units as
// curves_scene.h.
#pragma once

#include <string>
#include <vector>

#include "engine/scene/scene.h"

namespace squama::scene {

struct HistogramMarker {
  std::string name;
  double value = 0.0;
};

// Non-finite values are skipped; UserError naming `title` when none is left.
Scene histogram_scene(const std::vector<double>& values, int bins,
                      const std::vector<HistogramMarker>& markers, const std::string& x_label,
                      const std::string& title);

}  // namespace squama::scene
