// A scale type: one 3D-printed scale's friction profile, footprint and mesh.
// Read from scales/<id>.toml (see scales/README.md for the format).
#pragma once

#include <optional>
#include <string>

#include "engine/friction/friction_polygon.h"

namespace squama {

struct ScaleType {
  std::string id;
  std::string description;
  FrictionProfile mu{};                  // at 0,45,...,315 deg of the scale frame
  std::optional<FrictionProfile> mu_std;  // per-direction standard deviation (measured scales)
  double footprint_length_mm = 10.0;     // along the principal axis
  double footprint_width_mm = 10.0;
  std::string mesh;                      // path relative to the data dir (may be added later)
  std::string material;                  // what the part is printed in, e.g. "PLA" (empty: not given)
  std::string provenance = "nominal";    // "nominal" | "measured"
  std::string measurements;              // raw measurement file (measured scales)
  std::string source_file;               // where it was read from
  FrictionPolygon polygon;               // precomputed from mu
};

}  // namespace squama
