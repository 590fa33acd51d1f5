// SPDX-License-Identifier: Apache-2.0
// Merging union boundaries in the planar map, with crossings computed from the convex sums' edges.
//
// A partial union is kept as its boundary edges only. Merging k of them builds one planar map
// of all their edges (label 0, weight +1 with the region on the left, so windings count how
// many parts cover a face), and reads back the edges with covered faces on their left and none
// on their right. Each map edge remembers the input segment it lies on (PlanarMap::support), so
// the result's edges keep the lines of the original convex-sum edges: however many merges a
// point has been through, the crossings of the next merge are computed from input-sized
// integers (the kernel's fixed-width path) rather than from earlier constructed points.
#include "sum/union_boundary.hpp"

#include "msum/error.hpp"

namespace msum::detail {

SumLines::SumLines(const std::vector<ConvexPiece>& pieces) {
  first.reserve(pieces.size() + 1);
  first.push_back(0);
  for (const ConvexPiece& p : pieces) {
    points.insert(points.end(), p.begin(), p.end());
    first.push_back(static_cast<std::uint32_t>(points.size()));
  }
}

Boundary piece_boundary(const SumLines& lines, const std::vector<ConvexPiece>& pieces, std::size_t i) {
  Boundary b;
  const ConvexPiece& p = pieces[i];
  const std::uint32_t base = lines.first[i];
  const auto n = static_cast<std::uint32_t>(p.size());
  b.edges.reserve(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t next = (k + 1) % n;
    b.edges.push_back({p[k], p[next], base + k, base + next, 1, 0});
  }
  b.box = box_of(p);
  return b;
}

namespace {

// The covered region's boundary of a map: its halfedge cycles, with runs of collinear edges joined.
Boundary read_boundary(const PlanarMap& map, const std::vector<SupportedSegment>& inputs) {
  std::vector<char> covered(map.faces().size());
  for (std::uint32_t f = 0; f < covered.size(); ++f) covered[f] = map.winding(f, 0) > 0;
  Boundary out;
  const auto& he = map.halfedges();
  const std::vector<RatPoint>& v = map.vertices();
  Box box;
  for (const std::vector<std::uint32_t>& cycle : map.boundary_halfedge_cycles(covered)) {
    const std::size_t n = cycle.size();
    MSUM_CHECK(n >= 3);
    // Start after a corner so that no run of collinear edges wraps around the start.
    auto straight = [&](std::size_t k) {  // does the ring go straight on at the origin of cycle[k]?
      const std::uint32_t in = cycle[(k + n - 1) % n], out = cycle[k];
      return orientation(v[he[in].origin], v[he[out].origin], v[map.target(out)]) == Sign::Zero;
    };
    std::size_t start = 0;
    while (start < n && straight(start)) ++start;
    MSUM_CHECK(start < n);
    for (std::size_t k = 0; k < n;) {
      const std::uint32_t h = cycle[(start + k) % n];
      const SupportedSegment& line = inputs[map.support(h / 2)];
      std::size_t run = 1;
      while (k + run < n && straight((start + k + run) % n)) ++run;
      const std::uint32_t last = cycle[(start + k + run - 1) % n];
      const RatPoint& a = v[he[h].origin];
      out.edges.push_back({a, v[map.target(last)], line.line0, line.line1, 1, 0});
      box.xlo = std::min(box.xlo, a.fx());
      box.xhi = std::max(box.xhi, a.fx());
      box.ylo = std::min(box.ylo, a.fy());
      box.yhi = std::max(box.yhi, a.fy());
      k += run;
    }
  }
  out.box = box.widened();
  return out;
}

}  // namespace

Boundary merge_boundaries(const std::vector<const Boundary*>& parts, const SumLines& lines, ArrangementSize* size) {
  std::vector<SupportedSegment> all;
  std::size_t total = 0;
  for (const Boundary* b : parts) total += b->edges.size();
  all.reserve(total);
  for (const Boundary* b : parts) all.insert(all.end(), b->edges.begin(), b->edges.end());
  const PlanarMap map(all, lines.points, PlanarMapOptions{1, true});
  if (size) *size = {map.vertex_count(), map.edge_count(), map.bounded_face_count()};
  return read_boundary(map, all);
}

std::vector<RatPolygonWithHoles> boundary_polygons(const Boundary& boundary, const SumLines& lines) {
  const PlanarMap map(boundary.edges, lines.points, PlanarMapOptions{1, true});
  std::vector<char> covered(map.faces().size());
  for (std::uint32_t f = 0; f < covered.size(); ++f) covered[f] = map.winding(f, 0) > 0;
  return map.region_polygons(covered);
}

}  // namespace msum::detail
