#include "engine/contact/collide.h"

#include <box2d/b2_collision.h>
#include <box2d/b2_edge_shape.h>
#include <box2d/b2_polygon_shape.h>

#include "engine/util/check.h"

namespace squama {

namespace {

b2Vec2 to_b2(Vec2 v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y)};
}
Vec2 from_b2(b2Vec2 v) {
  return {v.x, v.y};
}

// The shape's vertices and normals copied in directly: b2PolygonShape::Set
// would weld vertices closer than 2.5 mm and recompute the hull.
void fill_polygon(const ConvexShape& s, float radius, b2PolygonShape& out) {
  SQUAMA_ASSERT(s.vertices.size() >= 3 && s.vertices.size() <= b2_maxPolygonVertices,
                "polygon size");
  out.m_count = static_cast<int32>(s.vertices.size());
  Vec2 c;
  for (size_t i = 0; i < s.vertices.size(); ++i) {
    out.m_vertices[i] = to_b2(s.vertices[i]);
    out.m_normals[i] = to_b2(s.normals[i]);
    c = c + s.vertices[i];
  }
  out.m_centroid = to_b2((1.0 / static_cast<double>(s.vertices.size())) * c);
  out.m_radius = radius;
}

}  // namespace

bool collide(const ConvexShape& a, const Pose2& xa, const ConvexShape& b, const Pose2& xb,
             double margin, ContactManifold& out) {
  out.count = 0;
  if (a.segment() && b.segment()) return false;
  // B in A's frame: R_a^T (p_b - p_a), R_a^T R_b.
  const Vec2 d = xb.p - xa.p;
  const Vec2 p{xa.c * d.x + xa.s * d.y, -xa.s * d.x + xa.c * d.y};
  const double rc = xa.c * xb.c + xa.s * xb.s, rs = xa.c * xb.s - xa.s * xb.c;
  b2Transform xf_a;
  xf_a.SetIdentity();
  b2Transform xf_b;
  xf_b.p = to_b2(p);
  xf_b.q.s = static_cast<float>(rs);
  xf_b.q.c = static_cast<float>(rc);
  // Box2D reports points whose separation is below the sum of the shapes'
  // radii: the rounding plus the margin, split between the two.
  const float ra = static_cast<float>(a.radius + 0.5 * margin);
  const float rb = static_cast<float>(b.radius + 0.5 * margin);
  // A in B's frame: the edge routine wants the segment first.
  const b2Transform xf_inv = b2MulT(xf_b, xf_a);
  b2Manifold m;
  m.pointCount = 0;
  bool flipped = false;
  b2PolygonShape pa, pb;
  if (a.segment() || b.segment()) {
    const ConvexShape& seg = a.segment() ? a : b;
    const ConvexShape& poly = a.segment() ? b : a;
    b2EdgeShape edge;
    edge.SetTwoSided(to_b2(seg.vertices[0]), to_b2(seg.vertices[1]));
    edge.m_radius = a.segment() ? ra : rb;
    fill_polygon(poly, a.segment() ? rb : ra, pb);
    if (a.segment()) {
      b2CollideEdgeAndPolygon(&m, &edge, xf_a, &pb, xf_b);
    } else {
      // The edge must come first: collide in B's frame with A as the polygon.
      b2CollideEdgeAndPolygon(&m, &edge, xf_a, &pb, xf_inv);
      flipped = true;
    }
  } else {
    fill_polygon(a, ra, pa);
    fill_polygon(b, rb, pb);
    b2CollidePolygons(&m, &pa, xf_a, &pb, xf_b);
  }
  if (m.pointCount == 0) return false;
  b2WorldManifold wm;
  if (!flipped) {
    wm.Initialize(&m, xf_a, static_cast<float>(a.radius), xf_b, static_cast<float>(b.radius));
  } else {
    // Computed with B (the segment) at the origin and A at xf_inv: map back.
    wm.Initialize(&m, xf_a, static_cast<float>(b.radius), xf_inv, static_cast<float>(a.radius));
    for (int i = 0; i < m.pointCount; ++i) wm.points[i] = b2Mul(xf_b, wm.points[i]);
    wm.normal = -b2Mul(xf_b.q, wm.normal);
  }
  const Vec2 n = xa.rotate_only(from_b2(wm.normal));
  const double len = norm(n);
  if (!(len > 0)) return false;
  out.normal = (1.0 / len) * n;
  for (int i = 0; i < m.pointCount; ++i) {
    const double sep = wm.separations[i];
    if (sep > margin) continue;
    out.point[out.count] = xa.apply(from_b2(wm.points[i]));
    out.separation[out.count] = sep;
    ++out.count;
  }
  return out.count > 0;
}

}  // namespace squama
