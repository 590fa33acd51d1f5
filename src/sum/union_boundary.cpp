// SPDX-License-Identifier: Apache-2.0
// Merging union boundaries in the planar map, with crossings computed from the convex sums' edges.
//
// A partial union is kept as its boundary edges only. Two are merged by unite_two (edge
// classification near the other part, region_union.cpp, no faces). Where a point's double
// approximation is unreliable, merge_boundaries instead builds one planar map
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
  std::size_t total = 0;
  for (const ConvexPiece& p : pieces) total += p.size();
  points.reserve(total);
  first.reserve(pieces.size() + 1);
  first.push_back(0);
  for (const ConvexPiece& p : pieces) {
    for (const RatPoint& q : p) points.push_back(&q);
    first.push_back(static_cast<std::uint32_t>(points.size()));
  }
}

void Boundary::append(const Boundary& b, std::uint32_t group) {
  const auto offset = static_cast<std::uint32_t>(rings.vertices.size());
  rings.vertices.insert(rings.vertices.end(), b.rings.vertices.begin(), b.rings.vertices.end());
  for (std::size_t r = 1; r < b.rings.starts.size(); ++r) {
    rings.starts.push_back(b.rings.starts[r] + offset);
    rings.groups.push_back(group);
  }
  box = {std::min(box.xlo, b.box.xlo), std::max(box.xhi, b.box.xhi), std::min(box.ylo, b.box.ylo),
         std::max(box.yhi, b.box.yhi)};
}

Boundary piece_boundary(const SumLines& lines, const std::vector<ConvexPiece>& pieces, std::size_t i) {
  Boundary b;
  const ConvexPiece& p = pieces[i];
  const std::uint32_t base = lines.first[i];
  const auto n = static_cast<std::uint32_t>(p.size());
  b.rings.vertices.reserve(n);
  for (std::uint32_t k = 0; k < n; ++k) b.rings.vertices.push_back({p[k], base + k, base + (k + 1) % n});
  b.rings.starts.push_back(n);
  b.rings.groups.push_back(0);
  b.box = box_of(p);
  return b;
}

namespace {

// The covered region's boundary of a map: its halfedge cycles, with runs of collinear edges
// joined across vertices that no other boundary edge touches (where rings touch, the vertex stays
// in both, so that edges of one boundary meet only at common ends: see SupportedRings::groups).
Boundary read_boundary(const PlanarMap& map, const std::vector<const Boundary*>& parts) {
  // support(e) indexes the parts' vertices one after another.
  auto input_vertex = [&](std::uint32_t k) -> const SupportedVertex& {
    for (const Boundary* b : parts) {
      if (k < b->rings.vertices.size()) return b->rings.vertices[k];
      k -= static_cast<std::uint32_t>(b->rings.vertices.size());
    }
    MSUM_CHECK(false);
    return parts.front()->rings.vertices.front();
  };
  std::vector<char> covered(map.faces().size());
  for (std::uint32_t f = 0; f < covered.size(); ++f) covered[f] = map.winding(f, 0) > 0;
  Boundary out;
  const auto& he = map.halfedges();
  const std::vector<RatPoint>& v = map.vertices();
  const std::vector<std::vector<std::uint32_t>> cycles = map.boundary_halfedge_cycles(covered);
  std::vector<std::uint8_t> leaving(v.size(), 0);  // boundary halfedges leaving each vertex (capped)
  for (const auto& cycle : cycles)
    for (std::uint32_t h : cycle) leaving[he[h].origin] = static_cast<std::uint8_t>(std::min(2, leaving[he[h].origin] + 1));
  Box box;
  for (const std::vector<std::uint32_t>& cycle : cycles) {
    const std::size_t n = cycle.size();
    MSUM_CHECK(n >= 3);
    // Does the ring go straight on through the origin of cycle[k], touched by no other ring?
    auto straight = [&](std::size_t k) {
      const std::uint32_t in = cycle[(k + n - 1) % n], out = cycle[k];
      return leaving[he[out].origin] == 1 &&
             orientation(v[he[in].origin], v[he[out].origin], v[map.target(out)]) == Sign::Zero;
    };
    // Start after a corner so that no run of collinear edges wraps around the start.
    std::size_t start = 0;
    while (start < n && straight(start)) ++start;
    MSUM_CHECK(start < n);
    for (std::size_t k = 0; k < n;) {
      const std::uint32_t h = cycle[(start + k) % n];
      const SupportedVertex& line = input_vertex(map.support(h / 2));
      std::size_t run = 1;
      while (k + run < n && straight((start + k + run) % n)) ++run;
      const RatPoint& a = v[he[h].origin];
      out.rings.vertices.push_back({a, line.line0, line.line1});
      box.xlo = std::min(box.xlo, a.fx());
      box.xhi = std::max(box.xhi, a.fx());
      box.ylo = std::min(box.ylo, a.fy());
      box.yhi = std::max(box.yhi, a.fy());
      k += run;
    }
    out.rings.starts.push_back(static_cast<std::uint32_t>(out.rings.vertices.size()));
    out.rings.groups.push_back(0);
  }
  out.box = box.widened();
  return out;
}

}  // namespace

Boundary merge_boundaries(const std::vector<const Boundary*>& parts, const SumLines& lines, ArrangementSize* size) {
  // Each part's edges meet only at common vertices: one group per part.
  std::vector<const SupportedRings*> rings;
  rings.reserve(parts.size());
  for (const Boundary* b : parts) rings.push_back(&b->rings);
  const PlanarMap map(rings, lines.points, PlanarMapOptions{1, true});
  if (size) *size = {map.vertex_count(), map.edge_count(), map.bounded_face_count()};
  return read_boundary(map, parts);
}

Boundary unite_two(const Boundary& a, const Boundary& b, const SumLines& lines, ArrangementSize* size,
                   RegionUnionWorkspace* workspace) {
  CutSize cut;
  std::optional<SupportedRings> rings = unite_regions(a.rings, b.rings, lines.points, &cut, workspace);
  if (!rings) return merge_boundaries({&a, &b}, lines, size);
  if (size) *size = {cut.vertices, cut.edges, 0};
  Boundary out;
  out.rings = std::move(*rings);
  Box box;
  for (const SupportedVertex& v : out.rings.vertices) {
    box.xlo = std::min(box.xlo, v.point.fx());
    box.xhi = std::max(box.xhi, v.point.fx());
    box.ylo = std::min(box.ylo, v.point.fy());
    box.yhi = std::max(box.yhi, v.point.fy());
  }
  out.box = box.widened();
  return out;
}

std::vector<RatPolygonWithHoles> boundary_polygons(const Boundary& boundary, const SumLines& lines) {
  // The rings of one boundary meet only at common vertices: one group, so no pair is tested.
  const PlanarMap map({&boundary.rings}, lines.points, PlanarMapOptions{1, true});
  std::vector<char> covered(map.faces().size());
  for (std::uint32_t f = 0; f < covered.size(); ++f) covered[f] = map.winding(f, 0) > 0;
  return map.region_polygons(covered);
}

}  // namespace msum::detail
