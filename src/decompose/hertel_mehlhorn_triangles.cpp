// SPDX-License-Identifier: Apache-2.0
// Hertel-Mehlhorn on a triangulation of a polygon with holes (no bridges): O(n) after pairing.
//
// Hertel and Mehlhorn's 4-approximation of the minimum convex decomposition (as in
// hertel_mehlhorn.cpp, which works on a bridged vertex ring). Here the triangles come from
// monotone_triangulation.cpp and live on the rings themselves. Steps: (1) one halfedge per
// triangle side, next / prev around its triangle; a side that is not a ring edge (v -> next[v])
// is a diagonal, and its two halfedges are paired by sorting on their ends (O(n log n));
// (2) one pass over the diagonals in that order: the diagonal u -> w (twin w -> u) is
// inessential when merging its two faces keeps both ends convex, i.e. convex_turn(p, u, q) with
// p -> u the halfedge before u -> w and u -> q the one after w -> u, and likewise at w; an
// inessential diagonal is removed at once by splicing the two face cycles, O(1); (3) the faces
// left, traced once. Removing a diagonal only widens the angles at the ends of the others, so a
// diagonal found essential stays essential, and every remaining one is essential at a reflex end:
// at most 2r diagonals are kept. Without holes that is at most 2r + 1 pieces; h holes take h of
// the kept diagonals to join them, so at most 2r + 1 - h pieces.
// Predicates: convex_turn on grid points (exact).
#include <algorithm>

#include "decompose/decompose_internal.hpp"
#include "decompose/monotone.hpp"

namespace msum::decompose_detail {

VertexPieces hertel_mehlhorn_of_triangles(const RingVertices& rings, const std::vector<Triangle>& triangles) {
  const std::size_t m = 3 * triangles.size();
  std::vector<std::size_t> from(m), next(m), prev(m), twin(m, m);
  std::vector<std::size_t> diagonal_halfedges;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t h = 3 * t + k;
      from[h] = triangles[t][k];
      next[h] = 3 * t + (k + 1) % 3;
      prev[h] = 3 * t + (k + 2) % 3;
      if (rings.next[from[h]] != triangles[t][(k + 1) % 3]) diagonal_halfedges.push_back(h);
    }
  }
  auto to = [&](std::size_t h) { return from[next[h]]; };
  auto key = [&](std::size_t h) { return std::make_pair(std::min(from[h], to(h)), std::max(from[h], to(h))); };
  std::sort(diagonal_halfedges.begin(), diagonal_halfedges.end(),
            [&](std::size_t a, std::size_t b) { return key(a) != key(b) ? key(a) < key(b) : a < b; });
  MSUM_CHECK(diagonal_halfedges.size() % 2 == 0);
  std::vector<std::size_t> diagonals;  // one halfedge per diagonal
  for (std::size_t i = 0; i < diagonal_halfedges.size(); i += 2) {
    const std::size_t a = diagonal_halfedges[i], b = diagonal_halfedges[i + 1];
    MSUM_CHECK(key(a) == key(b) && from[a] == to(b));
    twin[a] = b;
    twin[b] = a;
    diagonals.push_back(a);
  }

  const std::vector<Point>& pts = rings.points;
  std::vector<char> alive(m, 1);
  std::size_t kept = 0;
  for (const std::size_t h : diagonals) {
    const std::size_t t = twin[h];
    const std::size_t u = from[h], w = from[t];
    // At u the merged face runs p -> u -> q, at w it runs y -> w -> x.
    const bool at_u = convex_turn(pts[from[prev[h]]], pts[u], pts[to(next[t])]);
    const bool at_w = convex_turn(pts[from[prev[t]]], pts[w], pts[to(next[h])]);
    if (!at_u || !at_w) {
      ++kept;
      continue;
    }
    // Splice: ... -> prev(h) -> next(t) -> ... and ... -> prev(t) -> next(h) -> ...
    const std::size_t ph = prev[h], nh = next[h], pt = prev[t], nt = next[t];
    next[ph] = nt;
    prev[nt] = ph;
    next[pt] = nh;
    prev[nh] = pt;
    alive[h] = alive[t] = 0;
  }

  VertexPieces out;
  out.diagonals = kept;
  std::vector<char> seen(m, 0);
  for (std::size_t h0 = 0; h0 < m; ++h0) {
    if (!alive[h0] || seen[h0]) continue;
    std::vector<std::size_t> piece;
    for (std::size_t h = h0; !seen[h]; h = next[h]) {
      MSUM_CHECK(alive[h]);
      seen[h] = 1;
      piece.push_back(from[h]);
    }
    out.pieces.push_back(std::move(piece));
  }
  return out;
}

}  // namespace msum::decompose_detail
