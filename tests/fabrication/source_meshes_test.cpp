#include "fabrication/source_meshes.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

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
  // The key chamfers are vertical too, but face +x and sideways at 45 deg.
  const ChassisParams c;
  const TriMesh m = sawtooth_scale_mesh(10e-3, 10e-3, c);
  double facing_back = 0, ramps = 0, chamfers = 0;  // areas, m^2
  for (const auto& t : m.triangles) {
    const Point3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &d = m.vertices[t[2]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = d[0] - a[0], vy = d[1] - a[1], vz = d[2] - a[2];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double area = 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
    const double zmin = std::min({a[2], b[2], d[2]});
    if (zmin < c.plate_thickness - 1e-9 || std::abs(nx) < 1e-9 * area) continue;  // plug or y sides
    if (std::abs(nz) > 1e-9 * area) {
      CHECK(nx > 0);  // ramps descend toward +x
      CHECK(nz > 0);
      ramps += area;
    } else if (std::abs(ny) > 1e-9 * area) {
      CHECK(std::abs(std::abs(ny) - nx) < 1e-6 * area);  // 45 deg, facing +x
      chamfers += area;
    } else {
      CHECK(nx < 0);
      facing_back += area;
    }
  }
  // Three inner vertical faces 1.5 mm high; the one at x = 2.5 mm is narrowed
  // by the 3 mm chamfers to 9 mm. Ramps: four, 2.5 mm long and 1.5 mm high.
  CHECK(facing_back == Approx(1.5e-3 * (10e-3 + 10e-3 + 9e-3)).epsilon(1e-6));
  CHECK(ramps > 4 * 2.5e-3 * 9e-3);
  CHECK(chamfers > 0);
}

TEST_CASE("source meshes: both scale plugs have the keyed footprint, +x corners chamfered") {
  const ChassisParams c;
  const double a = c.key_chamfer;
  for (const TriMesh& m : {sawtooth_scale_mesh(10e-3, 10e-3, c), pad_scale_mesh(10e-3, 10e-3, c)}) {
    const Box3 b = bounding_box(m);
    CHECK(b.min[0] == Approx(-5e-3));
    CHECK(b.max[0] == Approx(5e-3));
    CHECK(b.max[1] == Approx(5e-3));
    // The bed face (z = 0) is the 10 x 10 mm square less two a x a / 2 corners.
    double bottom = 0;
    for (const auto& t : m.triangles) {
      const Point3 &p = m.vertices[t[0]], &q = m.vertices[t[1]], &r = m.vertices[t[2]];
      if (std::max({p[2], q[2], r[2]}) > 1e-12) continue;
      bottom += 0.5 * std::abs((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
    }
    CHECK(bottom == Approx(1e-4 - a * a).epsilon(1e-9));
    // No material beyond the chamfer line x + y = 10 mm - a in the +x corners.
    for (const Point3& p : m.vertices) CHECK(p[0] + std::abs(p[1]) <= 10e-3 - a + 1e-12);
  }
}

TEST_CASE("source meshes: the servo envelope is LX-16A sized, 45 x 25 x 36 mm") {
  const Box3 b = bounding_box(servo_envelope_mesh());
  CHECK((b.max[0] - b.min[0]) == Approx(45e-3));
  CHECK((b.max[1] - b.min[1]) == Approx(25e-3));
  CHECK((b.max[2] - b.min[2]) == Approx(36e-3));
}
