// The dense grid's picture (squama grid): the score over the first two free
// links' orientations as coloured cells, the other free links held at the
// best design's values (a slice through the best), the best cell circled.
// One free link: a strip. Chart units as curves_scene.h.
#pragma once

#include <string>
#include <vector>

#include "engine/model/project.h"
#include "engine/scene/scene.h"

namespace squama::scene {

// `designs` and `scores` as design_grid.h gives them (NaN: diverged, drawn grey).
Scene grid_heatmap_scene(const Project& project, const std::vector<std::vector<double>>& designs,
                         const std::vector<double>& scores, long best, double step,
                         const std::string& score_label);

}  // namespace squama::scene
