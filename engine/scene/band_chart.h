// A chart of series with their spread: each series a mean line over a shaded
// band of mean +- std (Fig. 6's seeds), in palette::series colours, with a
// legend; every band is drawn before every mean line. Series may have different x values. Chart
// units as curves_scene.h.
#pragma once

#include <string>
#include <vector>

#include "engine/scene/scene.h"

namespace squama::scene {

struct BandSeries {
  std::string name;
  std::vector<double> x, mean, std;  // one entry per point; non-finite points are skipped
};

// UserError naming `title` when no series has a finite point.
Scene band_chart_scene(const std::vector<BandSeries>& series, const std::string& x_label,
                       const std::string& title);

}  // namespace squama::scene
