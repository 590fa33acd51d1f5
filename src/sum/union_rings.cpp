// SPDX-License-Identifier: Apache-2.0
// Union building blocks: covered-region boundary of weighted rings, and rings to polygons.
//
// Assembly: counter-clockwise rings are outer boundaries and clockwise rings holes. Each hole
// belongs to the smallest outer ring containing the midpoint of its first edge: rings never cross
// and that midpoint lies on no other ring, so the outer rings containing it are nested.
#include <algorithm>
#include <cmath>

#include "msum/error.hpp"
#include "sum/union_rings.hpp"

namespace msum::detail {

namespace {

// Drops vertices where the ring goes straight on (the arrangement keeps former split points).
void drop_collinear(RatRing& ring) {
  RatRing out;
  out.reserve(ring.size());
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const RatPoint& prev = ring[(i + n - 1) % n];
    const RatPoint& next = ring[(i + 1) % n];
    if (orientation(prev, ring[i], next) != Sign::Zero) out.push_back(ring[i]);
  }
  // A boundary ring of a region is never straight everywhere; a vertex removed here is one
  // where the ring continues in the same direction (it cannot fold back: edges are distinct).
  MSUM_CHECK(out.size() >= 3);
  ring = std::move(out);
}

}  // namespace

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
    drop_collinear(ring);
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
    const RatPoint mid((hole[0].x() + hole[1].x()) / 2, (hole[0].y() + hole[1].y()) / 2);
    std::size_t best = outers.size();
    for (std::size_t i = 0; i < outers.size(); ++i) {
      if (!outer_box[i].contains(mid.fx(), mid.fy())) continue;
      if (best != outers.size() && outer_area[i] >= outer_area[best]) continue;
      Location loc = locate(outers[i], mid);
      MSUM_CHECK(loc != Location::Boundary);
      if (loc == Location::Inside) best = i;
    }
    MSUM_CHECK(best != outers.size());
    result[best].holes.push_back(std::move(hole));
  }
  for (std::size_t i = 0; i < outers.size(); ++i) result[i].outer = std::move(outers[i]);
  canonicalize(result);
  return result;
}

}  // namespace msum::detail
