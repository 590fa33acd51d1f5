// SPDX-License-Identifier: Apache-2.0
// Regions of a planar map as polygons with holes, and chosen edges as maximal segments.
//
// A region is a set of faces. Faces joined across edges with the region on both sides form its
// connected parts; each part has exactly one counter-clockwise boundary ring (after the
// boundary walk is cut where it touches itself) and its clockwise rings are its holes. The
// face on the left of a ring's first halfedge names its part, so holes are assigned without
// point location. A ring's orientation is decided by one predicate at its smallest vertex, which
// is a strict corner once straight vertices are removed.
#include <algorithm>
#include <numeric>
#include <cstdint>

#include "msum/arrangement.hpp"
#include "msum/error.hpp"

namespace msum {

namespace {

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// A ring as vertex indices: the vertices are in lexicographic order, so comparing indices
// compares points, and the smallest index is the lexicographically smallest vertex.
using IndexRing = std::vector<std::uint32_t>;

// Counter-clockwise test of a simple ring without straight vertices: the turn at its smallest
// vertex, which the ring starts at.
bool counter_clockwise(const IndexRing& ring, const std::vector<RatPoint>& vertices) {
  const Sign s = orientation(vertices[ring.back()], vertices[ring[0]], vertices[ring[1]]);
  MSUM_CHECK(s != Sign::Zero);
  return s == Sign::Positive;
}

struct IndexPolygon {
  IndexRing outer;
  std::vector<IndexRing> holes;
  bool operator<(const IndexPolygon& o) const { return outer != o.outer ? outer < o.outer : holes < o.holes; }
};

RatRing points_of(const IndexRing& ring, const std::vector<RatPoint>& vertices) {
  RatRing out;
  out.reserve(ring.size());
  for (std::uint32_t v : ring) out.push_back(vertices[v]);
  return out;
}

}  // namespace

RatRing PlanarMap::cycle_points(std::uint32_t start) const {
  RatRing ring;
  std::uint32_t h = start;
  do {
    ring.push_back(vertices_[halfedges_[h].origin]);
    h = halfedges_[h].next;
  } while (h != start);
  return ring;
}

std::vector<RatPolygonWithHoles> PlanarMap::region_polygons(const std::vector<char>& in) const {
  MSUM_CHECK(in.size() == faces_.size());
  std::vector<std::uint32_t> parent(faces_.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::uint32_t e = 0; e < edge_count(); ++e) {
    const std::uint32_t f = halfedges_[2 * e].face, g = halfedges_[2 * e + 1].face;
    if (in[f] && in[g]) parent[find(parent, f)] = find(parent, g);
  }
  // Boundary rings as vertex indices, in canonical form directly (DESIGN.md, "Exactness
  // contract"): the walk keeps the region on its left, so outer rings run counter-clockwise and
  // holes clockwise; straight vertices are dropped (one pass suffices: a boundary never folds
  // back, so dropping a vertex leaves its neighbours' turns as they were), and each ring starts at
  // its smallest vertex. Rings and polygons sort by index sequences, which is the order of their
  // point sequences, so no point is compared or copied before the result is built.
  std::vector<IndexPolygon> polygons;
  std::vector<std::size_t> polygon_of_part(faces_.size(), SIZE_MAX);  // by the part's root face
  std::vector<std::pair<std::uint32_t, IndexRing>> holes;
  IndexRing walk;
  for (const std::vector<std::uint32_t>& cycle : boundary_halfedge_cycles(in)) {
    walk.clear();
    for (std::uint32_t h : cycle) walk.push_back(halfedges_[h].origin);
    const std::size_t n = walk.size();
    IndexRing ring;
    ring.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const RatPoint& u = vertices_[walk[(i + n - 1) % n]];
      const RatPoint& w = vertices_[walk[(i + 1) % n]];
      if (orientation(u, vertices_[walk[i]], w) != Sign::Zero) ring.push_back(walk[i]);
    }
    MSUM_CHECK(ring.size() >= 3);
    std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end()), ring.end());
    const std::uint32_t part = find(parent, halfedges_[cycle.front()].face);
    if (counter_clockwise(ring, vertices_)) {
      MSUM_CHECK(polygon_of_part[part] == SIZE_MAX);
      polygon_of_part[part] = polygons.size();
      polygons.push_back(IndexPolygon{std::move(ring), {}});
    } else {
      holes.emplace_back(part, std::move(ring));
    }
  }
  for (auto& [part, ring] : holes) {
    MSUM_CHECK(polygon_of_part[part] != SIZE_MAX);
    polygons[polygon_of_part[part]].holes.push_back(std::move(ring));
  }
  for (IndexPolygon& p : polygons) std::sort(p.holes.begin(), p.holes.end());
  std::sort(polygons.begin(), polygons.end());
  std::vector<RatPolygonWithHoles> out;
  out.reserve(polygons.size());
  for (const IndexPolygon& p : polygons) {
    RatPolygonWithHoles polygon{points_of(p.outer, vertices_), {}};
    polygon.holes.reserve(p.holes.size());
    for (const IndexRing& h : p.holes) polygon.holes.push_back(points_of(h, vertices_));
    out.push_back(std::move(polygon));
  }
  return out;
}

PointsAndSegments PlanarMap::points_and_segments(const std::vector<char>& edge_in, const std::vector<char>& vertex_in) const {
  PointsAndSegments out;
  // Chosen edges (a, b), a < b (halfedge 2e runs from the smaller vertex), sorted by a: the
  // chosen edges leaving a vertex upwards in the order are then one binary search away.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> chosen;
  std::vector<char> on_chosen_edge(vertices_.size(), 0);
  for (std::uint32_t e = 0; e < edge_count(); ++e) {
    if (!edge_in[e]) continue;
    const std::uint32_t a = halfedges_[2 * e].origin, b = halfedges_[2 * e + 1].origin;
    chosen.emplace_back(a, b);
    on_chosen_edge[a] = on_chosen_edge[b] = 1;
  }
  if (!chosen.empty()) {
    std::sort(chosen.begin(), chosen.end());
    // The chosen edge from `at` to a larger vertex that continues a -> b straight on, if any.
    auto continues = [&](std::uint32_t a, std::uint32_t b, std::uint32_t at) -> std::int64_t {
      auto it = std::lower_bound(chosen.begin(), chosen.end(), std::make_pair(at, 0u));
      for (; it != chosen.end() && it->first == at; ++it) {
        if (orientation(vertices_[a], vertices_[b], vertices_[it->second]) == Sign::Zero) return it->second;
      }
      return -1;
    };
    // An edge is the first of its chain unless a chosen edge ends at its smaller vertex on the
    // same line (collinear edges meet only end to end: edges never overlap).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> by_end(chosen.size());
    for (std::size_t k = 0; k < chosen.size(); ++k) by_end[k] = {chosen[k].second, chosen[k].first};
    std::sort(by_end.begin(), by_end.end());
    auto starts_chain = [&](std::uint32_t a, std::uint32_t b) {
      auto it = std::lower_bound(by_end.begin(), by_end.end(), std::make_pair(a, 0u));
      for (; it != by_end.end() && it->first == a; ++it) {
        if (orientation(vertices_[it->second], vertices_[a], vertices_[b]) == Sign::Zero) return false;
      }
      return true;
    };
    for (const auto& [a, b] : chosen) {
      if (!starts_chain(a, b)) continue;
      std::uint32_t end = b;
      for (std::int64_t next; (next = continues(a, end, end)) >= 0;) end = static_cast<std::uint32_t>(next);
      out.segments.emplace_back(vertices_[a], vertices_[end]);
    }
  }
  for (std::uint32_t v = 0; v < vertices_.size(); ++v) {
    if (vertex_in[v] && !on_chosen_edge[v]) out.points.push_back(vertices_[v]);
  }
  // Points come in vertex order, which is lexicographic; segments are sorted by their ends.
  std::sort(out.segments.begin(), out.segments.end(), [](const auto& s, const auto& t) {
    const Sign first = compare_xy(s.first, t.first);
    return first != Sign::Zero ? first == Sign::Negative : compare_xy(s.second, t.second) == Sign::Negative;
  });
  return out;
}

}  // namespace msum
