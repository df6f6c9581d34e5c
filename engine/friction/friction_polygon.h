// The anisotropic friction set of one scale type (paper eq. 3, DESIGN.md).
//
// A profile mu_k, k = 0..7, gives the friction coefficient resisting sliding in
// direction u_k = (cos k*45deg, sin k*45deg) of the scale frame. The feasible
// friction forces per unit normal force are the polygon
//     F = { f : -f . u_k <= mu_k, k = 0..7 },
// cut by eight half-planes (bounded, 0 in its interior when every mu_k > 0).
// Maximal dissipation picks f = argmin_{f in F} v . f, a vertex of F.
// This is NOT the convex hull of the radar points: a low coefficient surrounded
// by high ones stays low.
#pragma once

#include <array>

#include "engine/util/vec2.h"

namespace squama {

constexpr int kProfilePoints = 8;
using FrictionProfile = std::array<double, kProfilePoints>;

// Unit direction u_k of profile point k in the scale frame.
Vec2 profile_direction(int k);

struct FrictionPolygon {
  FrictionProfile mu{};                   // the given coefficients
  std::array<Vec2, kProfilePoints> vertex{};  // counter-clockwise, per unit normal force
  int count = 0;                          // number of vertices (3..8)
  double min_support = 0.0;               // min over unit directions of max_{f in F} -v.f
};

// Builds the polygon. Requires every mu_k finite and > 0 (checked: InternalError
// otherwise; user-facing validation happens when scale files are read).
FrictionPolygon make_friction_polygon(const FrictionProfile& mu);

// Effective coefficient per profile direction: max_{f in F} -f . u_k. Equals mu_k
// when constraint k is active, and is smaller when it is redundant.
FrictionProfile effective_profile(const FrictionPolygon& polygon);

// Exact maximal-dissipation support point for sliding velocity v (any non-zero
// length), per unit normal force: argmin_{f in F} v . f. When v is normal to an
// edge (a tie between two vertices) the point of the edge opposite v is
// returned (clamped to the edge), so motion along a tied direction stays
// straight. Returns {0,0} for v = 0.
Vec2 support_exact(const FrictionPolygon& polygon, Vec2 v);

// Smoothed support: softmax-weighted vertices, weights exp(-(v^.p_j - min)/T).
// Continuous in the direction of v; converges to support_exact as T -> 0.
// Dissipative (-v . f > 0) whenever T * ln(8) < min_support.
Vec2 support_smoothed(const FrictionPolygon& polygon, Vec2 v, double temperature);

// Largest temperature that keeps the smoothed force dissipative for this polygon.
double max_dissipative_temperature(const FrictionPolygon& polygon);

}  // namespace squama
