// SPDX-License-Identifier: Apache-2.0
// The diagonal table of a vertex ring by walking the polygon's triangulation from each source: output-sensitive.
//
// A pair (v, w) is a diagonal of a simple polygon exactly when the open segment v w lies in the
// open interior. Such a segment starts inside a triangle at v (or along a triangulation diagonal
// at v) and crosses triangulation diagonals at interior points only. So, from v (the visibility
// walk over a triangulation, e.g. Guibas, Hershberger, Leven, Sharir, Tarjan 1987, Section 2, in
// its simplest form): for each triangle (v, a, b) the ends a and b are seen; across the side
// a b, with the open wedge of directions from v between a and b, enter the next triangle
// (b, a, c); c is seen when its direction lies strictly inside the wedge (on a wedge ray, the
// segment would pass through the vertex that bounds it); the wedge is cut to each of the sides
// a c and c b and the walk goes on across those that are diagonals while the wedge is not empty.
// Without holes the dual graph of the triangulation is a tree, so every triangle is entered at
// most once per source; with holes once per wedge of directions reaching it (the sides of a hole
// split them). O(triangles entered) per source, about the number of vertices seen, instead of
// O(n) pairs times O(n) edges. All directions of one walk lie in the half-plane of
// directions beyond the first side, so "further counter-clockwise" is one orientation.
// Predicates: grid orientations (exact in __int128).
// Bridged rings (holes, footnote 4): the walk runs on the polygon's own rings, recovered from
// the ring (its edges walked both ways are the bridges), and a pair seen there is kept when no
// bridge meets the open segment and the direction lies strictly inside the corner at a position
// of each end (a bridge end has two positions, one per side of the bridge): O(bridges) per pair
// seen. Where rings touch (a point with two outgoing ring edges) the caller tests every pair.
#include <algorithm>

#include "decompose/decompose_internal.hpp"
#include "decompose/monotone.hpp"
#include "kernel/budget_tick.hpp"

namespace msum::decompose_detail {

namespace {

class VisibilityWalk {
 public:
  VisibilityWalk(const std::vector<Point>& points, const std::vector<Triangle>& triangles)
      : pts_(points), tri_(triangles), across_(3 * triangles.size(), kNone) {
    // Pair the halfedges of shared sides: sort by (smaller end, larger end).
    std::vector<std::size_t> hs(3 * triangles.size());
    for (std::size_t h = 0; h < hs.size(); ++h) hs[h] = h;
    auto key = [&](std::size_t h) {
      const std::size_t a = from(h), b = to(h);
      return std::make_pair(std::min(a, b), std::max(a, b));
    };
    std::sort(hs.begin(), hs.end(), [&](std::size_t x, std::size_t y) { return key(x) < key(y); });
    for (std::size_t k = 0; k + 1 < hs.size(); ++k) {
      if (key(hs[k]) == key(hs[k + 1])) {
        across_[hs[k]] = hs[k + 1];
        across_[hs[k + 1]] = hs[k];
      }
    }
    around_.assign(points.size(), {});
    for (std::size_t h = 0; h < hs.size(); ++h) around_[from(h)].push_back(h);
  }

  /// Calls seen(w) for every w such that v w is a diagonal or a ring edge (seen more than once
  /// for triangulation edges at v).
  template <class Seen>
  void from_source(std::size_t v, Seen&& seen) {
    v_ = v;
    for (std::size_t h : around_[v]) {  // h = v -> a in triangle (v, a, b)
      const std::size_t a = to(h), b = to(next(h));
      seen(a);
      seen(b);
      pending_.push_back({next(h), a, b});
    }
    // An explicit stack: a walk along a long corridor crosses O(n) sides in a row.
    while (!pending_.empty()) {
      const Crossing x = pending_.back();
      pending_.pop_back();
      cross(x, seen);
    }
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  // Cross the side h = p -> q (p to the right seen from v) within the open wedge from ray v r
  // counter-clockwise to ray v l.
  struct Crossing {
    std::size_t h, r, l;
  };

  std::size_t from(std::size_t h) const { return tri_[h / 3][h % 3]; }
  std::size_t to(std::size_t h) const { return tri_[h / 3][(h % 3 + 1) % 3]; }
  std::size_t next(std::size_t h) const { return h / 3 * 3 + (h % 3 + 1) % 3; }
  Sign turn(std::size_t x, std::size_t y) const { return orientation(pts_[v_], pts_[x], pts_[y]); }

  template <class Seen>
  void cross(const Crossing& x, Seen& seen) {
    const std::size_t t = across_[x.h];
    if (t == kNone) return;  // a ring edge
    detail::budget_tick();
    const std::size_t r = x.r, l = x.l;
    // t = q -> p in the triangle (q, p, c).
    const std::size_t p = to(t), c = to(next(t)), q = from(t);
    if (turn(r, c) == Sign::Positive && turn(c, l) == Sign::Positive) seen(c);
    // Side p -> c: the wedge from max(r, p) to min(l, c); side c -> q: from max(r, c) to min(l, q).
    const std::size_t r1 = turn(r, p) == Sign::Positive ? p : r, l1 = turn(l, c) == Sign::Positive ? l : c;
    if (turn(r1, l1) == Sign::Positive) pending_.push_back({next(t), r1, l1});  // p -> c
    const std::size_t r2 = turn(r, c) == Sign::Positive ? c : r, l2 = turn(l, q) == Sign::Positive ? l : q;
    if (turn(r2, l2) == Sign::Positive) pending_.push_back({next(next(t)), r2, l2});  // c -> q
  }

  const std::vector<Point>& pts_;
  const std::vector<Triangle>& tri_;
  std::vector<std::size_t> across_;
  std::vector<std::vector<std::size_t>> around_;
  std::vector<Crossing> pending_;
  std::size_t v_ = 0;
};

}  // namespace

bool visibility_table(const VertexRing& ring, bool reflex_only, std::vector<unsigned char>& valid) {
  const std::size_t n = ring.size();
  if (n < 4) return false;
  // The vertices (distinct points) and their positions; a bridge end has two.
  std::vector<std::size_t> by_point(n);
  for (std::size_t i = 0; i < n; ++i) by_point[i] = i;
  std::sort(by_point.begin(), by_point.end(), [&](std::size_t a, std::size_t b) { return ring.points[a] < ring.points[b]; });
  std::vector<std::size_t> vertex_of(n);
  std::vector<std::vector<std::size_t>> positions;
  RingVertices rv;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = by_point[k];
    if (k == 0 || ring.points[i] != ring.points[by_point[k - 1]]) {
      rv.points.push_back(ring.points[i]);
      positions.emplace_back();
    }
    vertex_of[i] = rv.points.size() - 1;
    positions.back().push_back(i);
  }
  // Ring edges walked both ways are the bridges; the others are the rings of the polygon.
  std::vector<VertexPair> edges(n);
  for (std::size_t i = 0; i < n; ++i) edges[i] = {vertex_of[i], vertex_of[ring.next(i)]};
  std::vector<VertexPair> sorted = edges;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t m = rv.points.size();
  constexpr std::size_t kUnset = static_cast<std::size_t>(-1);
  rv.next.assign(m, kUnset);
  rv.prev.assign(m, kUnset);
  std::vector<VertexPair> bridges;
  for (const VertexPair& e : edges) {
    if (std::binary_search(sorted.begin(), sorted.end(), VertexPair{e.second, e.first})) {
      if (e.first < e.second) bridges.push_back(e);
      continue;
    }
    if (rv.next[e.first] != kUnset || rv.prev[e.second] != kUnset) return false;  // rings touch there
    rv.next[e.first] = e.second;
    rv.prev[e.second] = e.first;
  }
  for (std::size_t v = 0; v < m; ++v) {
    if (rv.next[v] == kUnset || rv.prev[v] == kUnset) return false;
  }
  const std::optional<std::vector<Triangle>> triangles = monotone_triangulation(rv);
  if (!triangles) return false;  // rings touch

  const std::vector<Point>& pts = rv.points;
  VisibilityWalk walk(pts, *triangles);
  std::vector<std::size_t> stamp(m, kUnset);
  for (std::size_t v = 0; v < m; ++v) {
    const std::vector<std::size_t>& pv = positions[v];
    if (reflex_only && std::none_of(pv.begin(), pv.end(), [&](std::size_t i) { return ring.reflex[i]; })) continue;
    walk.from_source(v, [&](std::size_t w) {
      if (stamp[w] == v) return;
      stamp[w] = v;
      // Seen inside the polygon; a bridge is boundary too.
      for (const VertexPair& b : bridges) {
        if (open_segment_meets(pts[v], pts[w], pts[b.first], pts[b.second])) return;
      }
      for (std::size_t i : pv) {
        for (std::size_t j : positions[w]) {
          if (j == ring.next(i) || i == ring.next(j)) continue;  // ring edges are not diagonals
          if (reflex_only && !ring.reflex[i] && !ring.reflex[j]) continue;
          if (!points_into_corner(ring, i, j) || !points_into_corner(ring, j, i)) continue;
          valid[i * n + j] = valid[j * n + i] = 1;
        }
      }
    });
  }
  return true;
}

std::optional<std::vector<std::pair<Point, Point>>> visible_reflex_pairs(const PolygonWithHoles& polygon) {
  const RingVertices rv = ring_vertices(polygon);
  const std::optional<std::vector<Triangle>> triangles = monotone_triangulation(rv);
  if (!triangles) return std::nullopt;  // rings touch
  const std::size_t m = rv.size();
  std::vector<char> reflex(m);
  for (std::size_t v = 0; v < m; ++v) {
    reflex[v] = orientation(rv.points[rv.prev[v]], rv.points[v], rv.points[rv.next[v]]) == Sign::Negative;
  }
  VisibilityWalk walk(rv.points, *triangles);
  std::vector<std::pair<Point, Point>> out;
  for (std::size_t v = 0; v < m; ++v) {
    if (!reflex[v]) continue;
    walk.from_source(v, [&](std::size_t w) {
      if (w > v && reflex[w] && w != rv.next[v] && w != rv.prev[v]) {
        out.emplace_back(std::min(rv.points[v], rv.points[w]), std::max(rv.points[v], rv.points[w]));
      }
    });
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace msum::decompose_detail
