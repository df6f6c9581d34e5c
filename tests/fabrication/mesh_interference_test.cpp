// fabrication/mesh_interference: the exact test every clearance check in
// the fabrication tests relies on (volume or surface shared).
#include "fabrication/mesh_interference.h"

#include <catch2/catch.hpp>

#include "fabrication/mesh_primitives.h"

using namespace squama;
using namespace squama::fab;

TEST_CASE(
    "mesh interference: overlap, containment and touching interfere, a gap of a micrometre does "
    "not") {
  const TriMesh a = box_mesh({0, 0, 0}, {1, 1, 1});
  CHECK(solids_interfere(a, box_mesh({0.5, 0.5, 0.5}, {2, 2, 2})));  // overlapping
  CHECK(solids_interfere(
      a, box_mesh({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8})));  // inside, no surface crossing
  CHECK(solids_interfere(box_mesh({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}), a));
  CHECK(solids_interfere(a, box_mesh({1, 0, 0}, {2, 1, 1})));  // a shared face
  CHECK_FALSE(solids_interfere(a, box_mesh({1 + 1e-6, 0, 0}, {2, 1, 1})));
  // A pin beside a wall, just clear of it and just into it, and through a plate.
  const TriMesh plate = box_mesh({-5, -5, 0}, {5, 5, 1});
  CHECK_FALSE(
      solids_interfere(cylinder_mesh({0, 0}, 1.0, -1, 2, 24), box_mesh({1.01, -5, 0}, {5, 5, 1})));
  CHECK(
      solids_interfere(cylinder_mesh({0, 0}, 1.0, -1, 2, 24), box_mesh({0.99, -5, 0}, {5, 5, 1})));
  CHECK(solids_interfere(cylinder_mesh({0, 0}, 1.0, -1, 2, 24), plate));
}
