// SPDX-License-Identifier: Apache-2.0
// Union building blocks: covered-region boundary of weighted rings, and rings to polygons.
//
// Assembly: counter-clockwise rings are outer boundaries and clockwise rings holes. Each hole
// belongs to the smallest outer ring containing a point of its boundary that lies on no other
// ring (rings never cross, so the outer rings containing it are nested). Rings may touch at
// points in the middle of an edge (collinear vertices are dropped), so the point is searched
// for: regression tests/data/regress/island-touching-hole-at-edge-midpoint.geojson.
#include <algorithm>
#include <cmath>

#include "msum/error.hpp"
#include "sum/union_rings.hpp"

namespace msum::detail {

void Box::add(const RatRing& ring) {
  for (const RatPoint& p : ring) {
    xlo = std::min(xlo, p.fx());
    xhi = std::max(xhi, p.fx());
    ylo = std::min(ylo, p.fy());
    yhi = std::max(yhi, p.fy());
  }
}

Box Box::widened() const {
  // Approximations are within 2^-51 relative of the exact values: widen by a relative 2^-40.
  const double mx = (std::fabs(xlo) + std::fabs(xhi)) * 0x1p-40 + 0x1p-1000;
  const double my = (std::fabs(ylo) + std::fabs(yhi)) * 0x1p-40 + 0x1p-1000;
  return {xlo - mx, xhi + mx, ylo - my, yhi + my};
}

Box box_of(const RatRing& ring) {
  Box b;
  b.add(ring);
  return b.widened();
}

Box box_of(const std::vector<RatRing>& rings) {
  Box b;
  for (const RatRing& r : rings) b.add(r);
  return b.widened();
}

std::vector<RatRing> boundary_rings(const Arrangement& arrangement) {
  std::vector<RatRing> rings;
  const std::vector<RatPoint>& v = arrangement.vertices();
  for (const std::vector<std::uint32_t>& cycle : arrangement.boundary_cycles()) {
    RatRing ring;
    ring.reserve(cycle.size());
    for (std::uint32_t id : cycle) ring.push_back(v[id]);
    // The arrangement keeps former split points where a ring goes straight on; a boundary ring
    // is never straight everywhere and never folds back (its edges are distinct).
    ring = without_straight_vertices(ring);
    MSUM_CHECK(ring.size() >= 3);
    rings.push_back(std::move(ring));
  }
  return rings;
}

std::vector<RatRing> union_rings(const std::vector<const RatRing*>& rings, ArrangementSize* size) {
  Arrangement arrangement(rings);
  if (size) *size = {arrangement.vertex_count(), arrangement.edge_count(), arrangement.bounded_face_count()};
  return boundary_rings(arrangement);
}

std::vector<RatPolygonWithHoles> assemble_polygons(std::vector<RatRing> rings) {
  std::vector<RatRing> outers, holes;
  for (RatRing& ring : rings) {
    Sign s = sign_of(twice_signed_area(ring));
    MSUM_CHECK(s != Sign::Zero);
    (s == Sign::Positive ? outers : holes).push_back(std::move(ring));
  }
  std::vector<RatPolygonWithHoles> result(outers.size());
  std::vector<mpq_class> outer_area(outers.size());
  std::vector<Box> outer_box(outers.size());
  for (std::size_t i = 0; i < outers.size(); ++i) {
    outer_area[i] = twice_signed_area(outers[i]);
    outer_box[i] = box_of(outers[i]);
  }
  for (RatRing& hole : holes) {
    // A point of the hole's boundary on no other ring: rings meet only at finitely many points,
    // so some point a + (b - a) / k of some edge will do (usually the first midpoint).
    std::size_t best = outers.size();
    bool placed = false;
    for (int k = 2; !placed; ++k) {
      MSUM_CHECK(k < 1000);
      for (std::size_t e = 0; e < hole.size() && !placed; ++e) {
        const RatPoint& a = hole[e];
        const RatPoint& b = hole[(e + 1) % hole.size()];
        const RatPoint sample(a.x() + (b.x() - a.x()) / k, a.y() + (b.y() - a.y()) / k);
        best = outers.size();
        bool on_a_ring = false;
        for (std::size_t i = 0; i < outers.size() && !on_a_ring; ++i) {
          if (!outer_box[i].contains(sample.fx(), sample.fy())) continue;
          const Location loc = locate(outers[i], sample);
          on_a_ring = loc == Location::Boundary;
          if (loc == Location::Inside && (best == outers.size() || outer_area[i] < outer_area[best])) best = i;
        }
        placed = !on_a_ring;
      }
    }
    MSUM_CHECK(best != outers.size());
    result[best].holes.push_back(std::move(hole));
  }
  for (std::size_t i = 0; i < outers.size(); ++i) result[i].outer = std::move(outers[i]);
  canonicalize(result);
  return result;
}

}  // namespace msum::detail
