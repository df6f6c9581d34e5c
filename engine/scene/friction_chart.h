// The radar chart of one scale type as mounted on a link: the raw profile
// mu_k and the effective profile (what maximal dissipation actually yields)
// at angles k*45deg + orientation, and the limit set -F (the friction
// resistance the polygon allows, drawn in the same directions), in the link
// frame (+x = link forward, to the right). Chart units: 1 = friction
// coefficient 1.
#pragma once

#include <string>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"
#include "engine/scale/scale_type.h"
#include "engine/scene/scene.h"

namespace squama::scene {

// Where raw/effective profile point k lands in chart coordinates.
Vec2 radar_point(double mu, int k, double orientation_rad);

// `title` defaults to the scale id and orientation.
Scene friction_chart_scene(const ScaleType& scale, double orientation_rad,
                           const std::string& title = "");

// One chart per link (the link's scale at its design orientation), side by
// side in link order; `only_link` >= 0 draws just that link.
Scene friction_charts_scene(const Project& project, const ScaleLibrary& scales, int only_link = -1);

}  // namespace squama::scene
