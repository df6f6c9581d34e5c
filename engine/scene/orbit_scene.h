// A simple 3D view of triangle meshes as a flat scene: a perspective camera
// orbiting the meshes' bounding box centre, back faces culled, each facet
// flat-shaded by its normal against a light fixed to the camera, facets in
// painter's order (farthest first). Enough for previewing printed parts.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/scene/scene.h"

namespace squama::scene {

// One mesh in any length unit; triangles counter-clockwise seen from outside.
struct MeshPart {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;
  Color color;
};

struct OrbitCamera {
  double yaw = -2.2;        // rad, azimuth of the eye about +z (0: eye on +x)
  double pitch = 0.75;      // rad, elevation of the eye above the xy plane
  double distance = 2.6;    // eye distance in bounding-sphere radii
  double fov_deg = 35.0;    // vertical field of view
};

// Facets shrunk below this projected area (scene units^2) are dropped, and at
// most `max_facets` of the nearest facets are kept, so that a detailed part
// stays cheap to draw every frame.
struct OrbitLimits {
  double min_area = 0.0;
  size_t max_facets = 20000;
};

// The picture plane spans about [-1, 1] vertically; the scene's extent fits
// the drawn facets. A title label is added when `title` is non-empty.
Scene orbit_scene(const std::vector<MeshPart>& parts, const OrbitCamera& camera,
                  const std::string& title = "", const OrbitLimits& limits = {});

// The shade of `base` for a facet whose normal makes cos = `lambert` with the light.
Color shaded(Color base, double lambert);

}  // namespace squama::scene
