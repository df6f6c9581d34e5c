#include "engine/friction/friction_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/util/angles.h"
#include "engine/util/check.h"

namespace squama {

Vec2 profile_direction(int k) {
  // Exact values at multiples of 45 degrees avoid tiny asymmetries.
  static const double h = std::sqrt(0.5);
  static const Vec2 dirs[kProfilePoints] = {{1, 0},  {h, h},   {0, 1},  {-h, h},
                                            {-1, 0}, {-h, -h}, {0, -1}, {h, -h}};
  return dirs[((k % kProfilePoints) + kProfilePoints) % kProfilePoints];
}

FrictionPolygon make_friction_polygon(const FrictionProfile& mu) {
  for (double m : mu) SQUAMA_ASSERT(std::isfinite(m) && m > 0, "friction coefficients must be > 0");
  FrictionPolygon poly;
  poly.mu = mu;
  // Half-plane k: n_k . f <= mu_k with n_k = -u_k. Candidate vertices are the
  // pairwise intersections that satisfy every constraint.
  const double scale = *std::max_element(mu.begin(), mu.end());
  const double tol = 1e-12 * scale;
  std::vector<Vec2> pts;
  for (int i = 0; i < kProfilePoints; ++i) {
    for (int j = i + 1; j < kProfilePoints; ++j) {
      Vec2 ni = -profile_direction(i), nj = -profile_direction(j);
      double det = cross(ni, nj);
      if (std::abs(det) < 1e-9) continue;  // parallel
      Vec2 p{(mu[i] * nj.y - mu[j] * ni.y) / det, (ni.x * mu[j] - nj.x * mu[i]) / det};
      bool feasible = true;
      for (int k = 0; k < kProfilePoints && feasible; ++k)
        feasible = dot(-profile_direction(k), p) <= mu[k] + tol * 10;
      if (!feasible) continue;
      bool dup = false;
      for (Vec2 q : pts) dup = dup || norm(p - q) < 1e-9 * scale;
      if (!dup) pts.push_back(p);
    }
  }
  std::sort(pts.begin(), pts.end(),
            [](Vec2 a, Vec2 b) { return std::atan2(a.y, a.x) < std::atan2(b.y, b.x); });
  SQUAMA_ASSERT(pts.size() >= 3 && pts.size() <= kProfilePoints, "friction polygon vertex count");
  poly.count = static_cast<int>(pts.size());
  std::copy(pts.begin(), pts.end(), poly.vertex.begin());
  // Minimum support over directions is attained at an edge normal: the distance
  // from the origin to the nearest edge line.
  double ms = std::numeric_limits<double>::infinity();
  for (int i = 0; i < poly.count; ++i) {
    Vec2 a = poly.vertex[i], b = poly.vertex[(i + 1) % poly.count];
    ms = std::min(ms, std::abs(cross(a, b)) / norm(b - a));
  }
  poly.min_support = ms;
  return poly;
}

FrictionProfile effective_profile(const FrictionPolygon& polygon) {
  FrictionProfile eff{};
  for (int k = 0; k < kProfilePoints; ++k) {
    Vec2 u = profile_direction(k);
    double best = -std::numeric_limits<double>::infinity();
    for (int j = 0; j < polygon.count; ++j) best = std::max(best, -dot(u, polygon.vertex[j]));
    eff[k] = std::min(best, polygon.mu[k]);
  }
  return eff;
}

Vec2 support_exact(const FrictionPolygon& polygon, Vec2 v) {
  double speed = norm(v);
  if (speed == 0.0) return {0.0, 0.0};
  double best = std::numeric_limits<double>::infinity();
  int arg = 0;
  for (int j = 0; j < polygon.count; ++j) {
    double s = dot(v, polygon.vertex[j]);
    if (s < best) {
      best = s;
      arg = j;
    }
  }
  // A tie with a neighbour means v is normal to that edge, and every point of
  // the edge dissipates equally. Take the one opposite v (the force
  // anti-parallel to v) clamped to the edge: the least lateral force, which
  // keeps a motion along a tied direction straight, as the set-valued law does.
  const double tie = 1e-12 * speed * polygon.mu[0] * 8.0;
  int prev = (arg + polygon.count - 1) % polygon.count, next = (arg + 1) % polygon.count;
  int other = dot(v, polygon.vertex[next]) - best <= tie   ? next
              : dot(v, polygon.vertex[prev]) - best <= tie ? prev
                                                           : -1;
  if (other < 0) return polygon.vertex[arg];
  Vec2 a = polygon.vertex[arg], b = polygon.vertex[other];
  Vec2 q = (best / (speed * speed)) * v;  // on the edge line, opposite v
  double t = dot(q - a, b - a) / dot(b - a, b - a);
  t = std::clamp(t, 0.0, 1.0);
  return a + t * (b - a);
}

Vec2 support_smoothed(const FrictionPolygon& polygon, Vec2 v, double temperature) {
  double speed = norm(v);
  if (speed == 0.0) return {0.0, 0.0};
  if (temperature <= 0.0) return support_exact(polygon, v);
  double s[kProfilePoints];
  double best = std::numeric_limits<double>::infinity();
  const double inv = 1.0 / speed;
  for (int j = 0; j < polygon.count; ++j) {
    s[j] = dot(v, polygon.vertex[j]) * inv;
    best = std::min(best, s[j]);
  }
  const double inv_t = 1.0 / temperature;
  double wsum = 0.0;
  Vec2 f{0.0, 0.0};
  for (int j = 0; j < polygon.count; ++j) {
    // Weights below e^-40 (4e-18, under double precision next to the best
    // vertex's weight 1) are skipped: most vertices, and most of the exp calls.
    double z = (s[j] - best) * inv_t;
    if (z > 40.0) continue;
    double w = std::exp(-z);
    wsum += w;
    f = f + w * polygon.vertex[j];
  }
  return (1.0 / wsum) * f;
}

double max_dissipative_temperature(const FrictionPolygon& polygon) {
  return polygon.min_support / std::log(static_cast<double>(kProfilePoints));
}

}  // namespace squama
