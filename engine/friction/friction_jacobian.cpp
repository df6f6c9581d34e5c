#include "engine/friction/friction_jacobian.h"

#include <cmath>
#include <limits>

namespace squama {

namespace {

// dg/dv in the scale frame for the smoothed support g(v^), per unit normal force.
Mat2 smoothed_support_jacobian(const FrictionPolygon& poly, Vec2 v, double speed, double t) {
  double sc[kProfilePoints];
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < poly.count; ++j) {
    sc[j] = dot(v, poly.vertex[j]) / speed;
    best = std::min(best, sc[j]);
  }
  double w[kProfilePoints], wsum = 0.0;
  Vec2 g{0, 0};
  for (int j = 0; j < poly.count; ++j) {
    w[j] = std::exp(-(sc[j] - best) / t);
    wsum += w[j];
    g = g + w[j] * poly.vertex[j];
  }
  g = (1.0 / wsum) * g;
  // Cov = sum w (p - g)(p - g)^T = sum w (p - g) p^T.
  Mat2 cov;
  for (int j = 0; j < poly.count; ++j) {
    double wj = w[j] / wsum;
    Vec2 d = poly.vertex[j] - g;
    cov.xx += wj * d.x * d.x;
    cov.xy += wj * d.x * d.y;
    cov.yy += wj * d.y * d.y;
  }
  cov.yx = cov.xy;
  // dg/dv = -(1/(T |v|)) Cov (I - u u^T), u = v^.
  Vec2 u = (1.0 / speed) * v;
  Mat2 P{1 - u.x * u.x, -u.x * u.y, -u.y * u.x, 1 - u.y * u.y};
  double k = -1.0 / (t * speed);
  return {k * (cov.xx * P.xx + cov.xy * P.yx), k * (cov.xx * P.xy + cov.xy * P.yy),
          k * (cov.yx * P.xx + cov.yy * P.yx), k * (cov.yx * P.xy + cov.yy * P.yy)};
}

}  // namespace

Mat2 speed_regularization_jacobian(Vec2 v, Vec2 g, double fn, double eps) {
  double speed = norm(v);
  if (speed == 0.0 || eps <= 0.0) return {};
  // d s(|v|)/d|v| = eps^2 / (|v|^2 + eps^2)^(3/2)
  double ds = fn * eps * eps / std::pow(speed * speed + eps * eps, 1.5) / speed;
  return {ds * g.x * v.x, ds * g.x * v.y, ds * g.y * v.x, ds * g.y * v.y};
}

Mat2 friction_force_jacobian(const FrictionPolygon& polygon, const FrictionLaw& law, Vec2 v,
                             double c, double s, double fn, JacobianPart part) {
  double speed = norm(v);
  if (speed == 0.0 || fn <= 0.0) {
    // At rest f ~ (fn/eps) |v| g(v^): direction-dependent; use the isotropic
    // lower bound -(fn/eps) * min_support as the damping.
    double k = law.eps > 0 ? -fn * polygon.min_support / law.eps : 0.0;
    return {k, 0, 0, k};
  }
  Vec2 vs = rotate(v, c, -s);  // scale frame
  Vec2 g = law.temperature > 0 ? support_smoothed(polygon, vs, law.temperature) : support_exact(polygon, vs);
  double sf = speed_factor(speed, law.eps);
  Mat2 J = speed_regularization_jacobian(vs, g, 1.0, law.eps);
  if (law.temperature > 0 && part == JacobianPart::full) {
    Mat2 G = smoothed_support_jacobian(polygon, vs, speed, law.temperature);
    J.xx += sf * G.xx;
    J.xy += sf * G.xy;
    J.yx += sf * G.yx;
    J.yy += sf * G.yy;
  }
  // Back to the caller's frame: R J R^T, R = rotation by (c, s).
  Mat2 RJ{c * J.xx - s * J.yx, c * J.xy - s * J.yy, s * J.xx + c * J.yx, s * J.xy + c * J.yy};
  Mat2 out{RJ.xx * c - RJ.xy * s, RJ.xx * s + RJ.xy * c, RJ.yx * c - RJ.yy * s, RJ.yx * s + RJ.yy * c};
  return {fn * out.xx, fn * out.xy, fn * out.yx, fn * out.yy};
}

}  // namespace squama
