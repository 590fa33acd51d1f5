// SPDX-License-Identifier: Apache-2.0
// Exact point location (inside, boundary, outside) in rings and polygons with holes.
//
// Crossing number with the half-open rule (an edge counts when exactly one end lies strictly
// above the query's horizontal line); a point on an edge is Boundary. Grid queries use grid
// orientations (__int128); rational queries use the kernel's filtered predicates. O(n).
#include <optional>

#include "polygon/ring_geometry_internal.hpp"

namespace msum {

namespace {

// The grid point of an integer query within the exact range, if it is one.
std::optional<Point> as_grid_point(const RatPoint& p) {
  if (!p.is_small()) return std::nullopt;
  if (!in_exact_range(p.ix()) || !in_exact_range(p.iy())) return std::nullopt;
  return Point{p.ix(), p.iy()};
}

// The crossing rule on ring[0 .. n), vertices read as RatPoints by `vertex(i)`: edges wholly
// above or below p are skipped by two comparisons; the others are tested for p on them, then
// for a crossing.
template <class Vertex>
Location crossing_rule(std::size_t n, const Vertex& vertex, const RatPoint& p) {
  bool inside = false;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = vertex(i);
    const auto& b = vertex((i + 1) % n);
    const Sign sa = compare_y(a, p), sb = compare_y(b, p);
    if (sa == sb && sa != Sign::Zero) continue;
    if (a == b) {  // not in a valid ring; tolerated so that the answer stays defined
      if (a == p) return Location::Boundary;
      continue;
    }
    if (on_segment(p, a, b)) return Location::Boundary;
    const bool a_above = sa == Sign::Positive, b_above = sb == Sign::Positive;
    if (a_above == b_above) continue;
    const Sign o = orientation(a, b, p);
    if (b_above ? o == Sign::Positive : o == Sign::Negative) inside = !inside;
  }
  return inside ? Location::Inside : Location::Outside;
}

Location locate_in(const Polygon& ring, const RatPoint& p, const std::optional<Point>& grid) {
  if (grid) return detail::locate_point(ring.vertices(), *grid);
  const Ring& r = ring.vertices();
  return crossing_rule(r.size(), [&r](std::size_t i) { return RatPoint(r[i]); }, p);  // no conversion of the ring
}

// The outer ring decides unless p is inside it; then a hole holding p puts it outside, and a
// hole through p puts it on the boundary. `in_ring` locates p in one ring.
template <class InRing>
Location locate_with_holes(const PolygonWithHoles& polygon, InRing&& in_ring) {
  const Location outer = in_ring(polygon.outer());
  if (outer != Location::Inside) return outer;
  for (const Polygon& hole : polygon.holes()) {
    switch (in_ring(hole)) {
      case Location::Inside: return Location::Outside;
      case Location::Boundary: return Location::Boundary;
      case Location::Outside: break;
    }
  }
  return Location::Inside;
}

}  // namespace

Location locate(const RatRing& ring, const RatPoint& p) {
  return crossing_rule(ring.size(), [&ring](std::size_t i) -> const RatPoint& { return ring[i]; }, p);
}

Location locate(const PolygonWithHoles& polygon, const RatPoint& p) {
  const std::optional<Point> grid = as_grid_point(p);
  return locate_with_holes(polygon, [&](const Polygon& ring) { return locate_in(ring, p, grid); });
}

Location locate(const PolygonWithHoles& polygon, const Point& offset, const RatPoint& p) {
  return locate_with_holes(polygon, [&](const Polygon& ring) {
    const Ring& r = ring.vertices();
    return crossing_rule(r.size(), [&](std::size_t i) { return RatPoint(r[i] + offset); }, p);
  });
}

}  // namespace msum
