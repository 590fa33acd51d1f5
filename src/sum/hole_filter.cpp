// SPDX-License-Identifier: Apache-2.0
// Fills holes that cannot change the sum: a hole narrower and lower than every component of the
// other operand is covered anyway (the same observation as CGAL's hole filter).
//
// Claim: if H is a hole of P and Q is connected with width(Q) >= width(H) or height(Q) >=
// height(H) (bounding boxes), then (P ∪ H) ⊕ Q = P ⊕ Q. For z = h + q with h in H, the set z − Q
// is connected, contains h, and its extent in that axis reaches the line through an extreme side
// of H's box, so it meets the boundary of H, which belongs to P: z lies in P ⊕ Q. For a set Q the
// hole must pass the test against every component. Filling never changes a component's box, so
// filling P's holes against Q and then Q's holes against the filled P keeps the sum.
#include <algorithm>

#include "msum/error.hpp"
#include "sum/hole_filter.hpp"

namespace msum::detail {

namespace {

struct Extent {
  Coord width = 0, height = 0;
};

Extent extent_of(const Polygon& ring) {
  Coord x0 = ring[0].x, x1 = ring[0].x, y0 = ring[0].y, y1 = ring[0].y;
  for (const Point& p : ring.vertices()) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return {x1 - x0, y1 - y0};
}

}  // namespace

std::optional<PolygonSet> fill_covered_holes(const PolygonSet& p, const PolygonSet& q, std::size_t* filled) {
  const bool any_holes = std::any_of(p.polygons().begin(), p.polygons().end(),
                                     [](const PolygonWithHoles& c) { return c.has_holes(); });
  if (!any_holes) return std::nullopt;
  std::vector<Extent> others;
  for (const PolygonWithHoles& c : q.polygons()) others.push_back(extent_of(c.outer()));
  std::size_t dropped = 0;
  std::vector<PolygonWithHoles> out;
  out.reserve(p.polygons().size());
  for (const PolygonWithHoles& c : p.polygons()) {
    std::vector<Ring> rings{c.outer().vertices()};
    for (const Polygon& hole : c.holes()) {
      const Extent h = extent_of(hole);
      const bool covered = std::all_of(others.begin(), others.end(),
                                       [&](const Extent& o) { return o.width >= h.width || o.height >= h.height; });
      if (covered) {
        ++dropped;
      } else {
        rings.push_back(hole.vertices());
      }
    }
    if (rings.size() == c.holes().size() + 1) {
      out.push_back(c);
    } else {
      // Removing holes from a valid polygon leaves a valid one.
      Result<PolygonWithHoles> r = PolygonWithHoles::from_rings(std::move(rings));
      MSUM_CHECK(r.ok());
      out.push_back(std::move(r.value()));
    }
  }
  if (dropped == 0) return std::nullopt;
  if (filled) *filled += dropped;
  return PolygonSet(std::move(out));
}

}  // namespace msum::detail
