// SPDX-License-Identifier: Apache-2.0
// Union of convex pieces by the arrangement algorithm (paper Section 2, Step 3).
//
// All piece edges go into one exact arrangement with weight +1 (pieces are counter-clockwise),
// so a face's coverage counts the pieces containing it. The boundary of the covered region is
// read off as rings (interior on the left); counter-clockwise rings are outer boundaries and
// clockwise rings holes. Each hole belongs to the smallest outer ring containing the midpoint
// of its first edge (rings never cross, so the containing outer rings are nested).
#include <algorithm>
#include <chrono>

#include "msum/arrangement.hpp"
#include "msum/error.hpp"
#include "msum/sum.hpp"

namespace msum {

namespace {

struct Box {
  double xlo, xhi, ylo, yhi;
  bool contains(double x, double y) const { return x >= xlo && x <= xhi && y >= ylo && y <= yhi; }
};

Box box_of(const RatRing& r) {
  Box b{r[0].fx(), r[0].fx(), r[0].fy(), r[0].fy()};
  for (const RatPoint& p : r) {
    b.xlo = std::min(b.xlo, p.fx());
    b.xhi = std::max(b.xhi, p.fx());
    b.ylo = std::min(b.ylo, p.fy());
    b.yhi = std::max(b.yhi, p.fy());
  }
  // Approximations are within 2^-52 relative: widen by a relative 2^-40 and one unit.
  auto widen = [](double lo, double hi, double& l, double& h) {
    double m = (std::abs(lo) + std::abs(hi)) * 0x1p-40 + 1e-300;
    l = lo - m;
    h = hi + m;
  };
  widen(b.xlo, b.xhi, b.xlo, b.xhi);
  widen(b.ylo, b.yhi, b.ylo, b.yhi);
  return b;
}

}  // namespace

std::vector<RatPolygonWithHoles> union_of_convex(const std::vector<ConvexPiece>& pieces, SumStats* stats,
                                                 std::vector<std::pair<RatPoint, RatPoint>>* edges) {
  std::vector<WeightedSegment> segments;
  std::size_t total = 0;
  for (const ConvexPiece& p : pieces) total += p.size();
  segments.reserve(total);
  for (const ConvexPiece& p : pieces) {
    for (std::size_t i = 0; i < p.size(); ++i) segments.push_back({p[i], p[(i + 1) % p.size()], 1});
  }
  Arrangement arr(segments);
  const std::vector<RatPoint>& v = arr.vertices();

  std::vector<RatRing> outers, holes;
  for (const std::vector<std::uint32_t>& cycle : arr.boundary_cycles()) {
    RatRing ring;
    ring.reserve(cycle.size());
    for (std::uint32_t id : cycle) ring.push_back(v[id]);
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

  if (stats) {
    stats->input_segments = segments.size();
    stats->arrangement_vertices = v.size();
    stats->arrangement_edges = arr.edge_count();
    stats->arrangement_faces = arr.bounded_face_count();
  }
  if (edges) {
    for (std::size_t h = 0; h < arr.halfedges().size(); h += 2) {
      edges->emplace_back(v[arr.halfedges()[h].origin], v[arr.target(static_cast<std::uint32_t>(h))]);
    }
  }
  return result;
}

}  // namespace msum
