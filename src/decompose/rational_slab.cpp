// SPDX-License-Identifier: Apache-2.0
// Horizontal slab decomposition of exact rational polygons with holes (the exact rational path).
//
// Why slabs and not ear clipping: the pieces come from the same exact planar map as every other
// decomposition here (trace_faces), holes need no bridges, and the only new geometry is a
// horizontal ray, whose hit points have the ray's height as y and one exact division as x.
// Steps: (1) for every ring vertex whose corner (region on the left of its ring) is reflex,
// shoot the west and east rays that point strictly into the corner (shoot_horizontal); (2) keep a
// chord when its midpoint lies inside the region (at a point where rings touch, the ring's corner
// may contain directions that leave the region); (3) merge chords shot from both ends; (4) trace
// the faces and check them. See rational_slab.hpp for the convexity argument and the costs.
#include "decompose/rational_slab.hpp"

#include <algorithm>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

namespace {

// A candidate first hit of a horizontal ray at height from.y: a boundary vertex on the ray's
// line, or the crossing of a non-horizontal edge (lo below the line, hi above it).
struct Candidate {
  bool is_point = true;
  RatPoint point;   // is_point
  RatPoint lo, hi;  // !is_point
};

// Sign of x(a) - x(b) at the ray's height (both on the ray's line).
Sign compare_at_height(const Candidate& a, const Candidate& b, const RatPoint& from) {
  if (a.is_point && b.is_point) return compare_x(a.point, b.point);
  // A point left of the upward edge lies west of the edge's crossing.
  if (a.is_point) return orientation(b.lo, b.hi, a.point) == Sign::Positive   ? Sign::Negative
                         : orientation(b.lo, b.hi, a.point) == Sign::Negative ? Sign::Positive
                                                                              : Sign::Zero;
  if (b.is_point) return -compare_at_height(b, a, from);
  return compare_x_at_y(a.lo, a.hi, b.lo, b.hi, from);
}

}  // namespace

std::optional<RatPoint> shoot_horizontal(const RatPoint& from, bool east,
                                         const std::vector<std::pair<RatPoint, RatPoint>>& edges) {
  const Sign ahead = east ? Sign::Positive : Sign::Negative;  // sign of x - from.x on the ray
  std::optional<Candidate> best;
  auto offer = [&](Candidate c) {
    if (!best || compare_at_height(c, *best, from) == -ahead) best = std::move(c);
  };
  for (const auto& [a, b] : edges) {
    const Sign sa = compare_y(a, from), sb = compare_y(b, from);
    if (sa == Sign::Zero && sb == Sign::Zero) {
      // On the ray's line. If it contains `from` and reaches ahead, the ray runs along it.
      const Sign xa = compare_x(a, from), xb = compare_x(b, from);
      if ((xa == ahead || xb == ahead) && (xa != ahead || xb != ahead)) return std::nullopt;
      // Otherwise its ends (vertices) are candidates below.
    }
    for (const auto* end : {&a, &b}) {
      if (compare_y(*end, from) == Sign::Zero && compare_x(*end, from) == ahead) offer({true, *end, {}, {}});
    }
    if (sa != Sign::Zero && sb != Sign::Zero && sa != sb) {
      const RatPoint& lo = sa == Sign::Negative ? a : b;
      const RatPoint& hi = sa == Sign::Negative ? b : a;
      // `from` left of the upward edge: the crossing is east of it. Zero: the edge passes through
      // `from` (another ring touching there), not a hit of the open ray.
      const Sign side = orientation(lo, hi, from);
      if (side == Sign::Zero) continue;
      if ((side == Sign::Positive) == east) offer({false, {}, lo, hi});
    }
  }
  if (!best) return std::nullopt;
  if (best->is_point) return best->point;
  const RatPoint step = from + RatPoint(Point{1, 0});
  return line_intersection(best->lo, best->hi, from, step);
}

std::vector<ConvexPiece> rational_slab(const RatPolygonWithHoles& polygon) {
  std::vector<const RatRing*> rings{&polygon.outer};
  for (const RatRing& h : polygon.holes) rings.push_back(&h);
  std::vector<Segment> boundary;
  std::vector<std::pair<RatPoint, RatPoint>> edges;
  for (const RatRing* ring : rings) {
    for (std::size_t i = 0; i < ring->size(); ++i) {
      const RatPoint& a = (*ring)[i];
      const RatPoint& b = (*ring)[(i + 1) % ring->size()];
      boundary.push_back({a, b});
      edges.emplace_back(a, b);
    }
  }
  auto inside = [&](const RatPoint& p) {
    if (locate(polygon.outer, p) != Location::Inside) return false;
    return std::all_of(polygon.holes.begin(), polygon.holes.end(),
                       [&](const RatRing& h) { return locate(h, p) == Location::Outside; });
  };
  const RatPoint west(Point{-1, 0}), east(Point{1, 0});
  std::vector<Segment> chords;
  for (const RatRing* ring : rings) {
    const std::size_t n = ring->size();
    for (std::size_t i = 0; i < n; ++i) {
      const RatPoint& u = (*ring)[(i + n - 1) % n];
      const RatPoint& v = (*ring)[i];
      const RatPoint& w = (*ring)[(i + 1) % n];
      if (orientation(u, v, w) != Sign::Negative) continue;  // convex or straight: no chord needed
      for (const bool to_east : {false, true}) {
        // The corner runs counter-clockwise from v->w to v->u; it is reflex, so its complement,
        // from v->u to v->w, is convex and a direction strictly inside the corner is one outside
        // that closed complement.
        const RatPoint t = v + (to_east ? east : west);
        if (orientation(v, u, t) != Sign::Negative && orientation(v, t, w) != Sign::Negative) continue;
        std::optional<RatPoint> hit = shoot_horizontal(v, to_east, edges);
        if (!hit) continue;
        const RatPoint mid = midpoint(v, *hit);
        if (!inside(mid)) continue;
        if (to_east) {
          chords.push_back({v, std::move(*hit)});
        } else {
          chords.push_back({std::move(*hit), v});
        }
      }
    }
  }
  sort_unique(chords);
  std::vector<ConvexPiece> pieces = trace_faces(boundary, chords);
  mpq_class total = 0, expected = twice_signed_area(polygon.outer);
  for (const RatRing& h : polygon.holes) expected += twice_signed_area(h);  // clockwise: negative
  for (const ConvexPiece& piece : pieces) {
    MSUM_CHECK(is_convex_ccw(piece));
    total += twice_signed_area(piece);
  }
  MSUM_CHECK(total == expected);
  return pieces;
}

}  // namespace msum::decompose_detail
