#include "fabrication/source_meshes.h"

#include <catch2/catch.hpp>

#include "engine/util/atomic_file.h"
#include "fabrication/fabricate.h"
#include "fabrication/mesh_io.h"
#include "fabrication/mesh_validity.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;
namespace fs = std::filesystem;

TEST_CASE("source meshes: every committed mesh in meshes/ is a closed 2-manifold solid") {
  int n = 0;
  for (const auto& e : fs::directory_iterator(test::source_dir() / "meshes")) {
    if (e.path().extension() != ".stl") continue;
    INFO(e.path());
    const std::vector<NamedMesh> m = read_mesh_file(e.path());
    REQUIRE(m.size() == 1);
    CHECK(check_solid(m[0].mesh).problems() == "");
    ++n;
  }
  CHECK(n >= 3);
}

TEST_CASE("source meshes: the committed files are exactly what the generator writes") {
  const fs::path dir = test::temp_dir("source_meshes");
  write_source_meshes(dir);
  for (const SourceMesh& s : source_meshes()) {
    INFO(s.file);
    CHECK(read_file(dir / s.file) == read_file(test::source_dir() / "meshes" / s.file));
  }
}

TEST_CASE("source meshes: above the plug, every vertical sawtooth face looks toward -x") {
  // Sliding along the principal axis +x meets only ramps; against it, vertical faces catch.
  const ChassisParams c;
  const TriMesh m = sawtooth_scale_mesh(10e-3, 10e-3, c);
  int facing_back = 0, ramps = 0;
  for (const auto& t : m.triangles) {
    const Point3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &d = m.vertices[t[2]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = d[0] - a[0], vy = d[1] - a[1], vz = d[2] - a[2];
    const double nx = uy * vz - uz * vy, nz = ux * vy - uy * vx;
    const double zmin = std::min({a[2], b[2], d[2]});
    if (zmin < c.plate_thickness - 1e-9 || std::abs(nx) < 1e-15) continue;
    if (std::abs(nz) < 1e-15) {
      CHECK(nx < 0);
      ++facing_back;
    } else {
      CHECK(nx > 0);  // ramps descend toward +x
      CHECK(nz > 0);
      ++ramps;
    }
  }
  CHECK(facing_back == 2 * 3);  // three inner vertical faces, two triangles each
  CHECK(ramps == 2 * 4);        // four ramps
}

TEST_CASE("source meshes: the servo envelope is LX-16A sized, 45 x 25 x 36 mm") {
  const Box3 b = bounding_box(servo_envelope_mesh());
  CHECK((b.max[0] - b.min[0]) == Approx(45e-3));
  CHECK((b.max[1] - b.min[1]) == Approx(25e-3));
  CHECK((b.max[2] - b.min[2]) == Approx(36e-3));
}
