#include "fabrication/mesh_measure.h"

#include <cmath>
#include <complex>
#include <numbers>

namespace squama::test {

double inner_wall_direction_deg(const fab::TriMesh& m, double length, double width) {
  std::complex<double> moment{0, 0};
  const double eps = 1e-3 * std::max(length, width);
  for (const auto& t : m.triangles) {
    const auto& a = m.vertices[t[0]];
    const auto& b = m.vertices[t[1]];
    const auto& c = m.vertices[t[2]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double area2 = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (area2 == 0 || std::abs(nz) > 1e-6 * area2) continue;  // not a vertical wall
    const double cx = (a[0] + b[0] + c[0]) / 3, cy = (a[1] + b[1] + c[1]) / 3;
    if (std::abs(cx) > length / 2 - eps || std::abs(cy) > width / 2 - eps) continue;  // outer wall
    moment += area2 * std::polar(1.0, 4.0 * std::atan2(ny, nx));
  }
  return std::arg(moment) / 4.0 * 180.0 / std::numbers::pi;
}

int through_holes(const fab::TriMesh& mesh) { return (2 - fab::euler_characteristic(mesh)) / 2; }

double angle_difference_deg(double a, double b, double period) {
  double d = std::fmod(a - b, period);
  if (d < 0) d += period;
  return std::min(d, period - d);
}

}  // namespace squama::test
