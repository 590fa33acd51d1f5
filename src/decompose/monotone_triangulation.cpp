// SPDX-License-Identifier: Apache-2.0
// Triangulation of a polygon with holes in O(n log n): monotone pieces, then each in linear time.
//
// Source: de Berg, Cheong, van Kreveld, Overmars, Computational Geometry: Algorithms and
// Applications, 3rd ed., Section 3.3 (TriangulateMonotonePolygon), after the monotone partition
// of Section 3.2 (monotone_partition.cpp). Holes need no bridges: the partition's diagonals join
// them to the rest, and every piece is a simple polygon monotone in the sweep order `above`.
//
// Steps: (1) the partition's diagonals; (2) the pieces, traced on the plane graph of ring edges
// and diagonals: around each vertex the diagonals are sorted by angle inside its corner, and
// arriving at w from u the walk leaves along the edge just clockwise of w -> u; (3) per piece,
// its two chains from the top vertex to the bottom one (counter-clockwise from the top is the
// left chain) merged in sweep order, then the stack algorithm: a vertex on the chain of the stack
// top cuts off triangles while they turn the right way (strictly: a straight vertex stays on the
// stack, so no triangle is flat); a vertex on the other chain fans to the whole stack.
// Degenerate fan: the apex u can lie on the line of a straight run s_k .. s_m of the stack chain
// (the chain bulges into the piece, so its edge lines reach the other chain); then the fan
// triangles (u, s_i, s_i+1), k <= i < m, are flat and (u, s_k-1, s_k) is in fact the triangle
// s_k-1, s_k, u with s_k+1 .. s_m on its side s_k u. That part is fanned from s_k-1 instead:
// (s_k-1, s_i, s_i+1) for k <= i < m and (s_k-1, s_m, u). The same number of triangles, none flat.
// Every triangle is checked to have positive area (MSUM_CHECK).
// Predicates: grid orientations (exact in __int128) and integer comparisons.
// Complexity: O(n log n) for the partition; O(n + d log d) for the pieces; O(n) for the stacks.
#include <algorithm>

#include "decompose/decompose_internal.hpp"
#include "decompose/monotone.hpp"

namespace msum::decompose_detail {

namespace {

// The pieces cut out by the diagonals, as counter-clockwise vertex cycles.
std::vector<std::vector<std::size_t>> trace_pieces(const RingVertices& rings, const std::vector<VertexPair>& diagonals) {
  const std::size_t n = rings.size();
  // around[v]: next[v], the diagonal ends counter-clockwise inside the corner, then prev[v].
  std::vector<std::vector<std::size_t>> around(n);
  for (const VertexPair& d : diagonals) {
    around[d.first].push_back(d.second);
    around[d.second].push_back(d.first);
  }
  for (std::size_t v = 0; v < n; ++v) {
    std::vector<std::size_t>& nb = around[v];
    const Point &o = rings.points[v], &r = rings.points[rings.next[v]];
    // Angle from o -> r counter-clockwise: half 0 is (0, 180) degrees, half 1 is [180, 360).
    // A diagonal lies strictly inside the corner, so never along o -> r.
    auto half = [&](std::size_t a) { return orientation(o, r, rings.points[a]) == Sign::Positive ? 0 : 1; };
    std::sort(nb.begin(), nb.end(), [&](std::size_t a, std::size_t b) {
      const int ha = half(a), hb = half(b);
      if (ha != hb) return ha < hb;
      return orientation(o, rings.points[a], rings.points[b]) == Sign::Positive;
    });
    nb.insert(nb.begin(), rings.next[v]);
    nb.push_back(rings.prev[v]);
  }
  // Outgoing edges of v: around[v][k] for k < size - 1 (the last is prev[v], incoming only).
  std::vector<std::vector<char>> used(n);
  for (std::size_t v = 0; v < n; ++v) used[v].assign(around[v].size() - 1, 0);
  std::vector<std::vector<std::size_t>> pieces;
  for (std::size_t start = 0; start < n; ++start) {
    for (std::size_t k0 = 0; k0 + 1 < around[start].size(); ++k0) {
      if (used[start][k0]) continue;
      std::vector<std::size_t> piece;
      std::size_t u = start, k = k0;
      while (!used[u][k]) {
        used[u][k] = 1;
        piece.push_back(u);
        const std::size_t w = around[u][k];
        const std::vector<std::size_t>& nb = around[w];
        // u among w's neighbours (never first: w -> u would be a ring edge walked backwards).
        const auto it = std::find(nb.begin() + 1, nb.end(), u);
        MSUM_CHECK(it != nb.end());
        k = static_cast<std::size_t>(it - nb.begin()) - 1;  // just clockwise of w -> u
        u = w;
        MSUM_CHECK(piece.size() <= n);
      }
      MSUM_CHECK(u == start && k == k0);
      pieces.push_back(std::move(piece));
    }
  }
  return pieces;
}

class MonotonePiece {
 public:
  MonotonePiece(const RingVertices& rings, std::vector<Triangle>& out) : rings_(rings), out_(out) {}

  void triangulate(const std::vector<std::size_t>& cycle) {
    const std::size_t k = cycle.size();
    MSUM_CHECK(k >= 3);
    if (k == 3) {
      emit(cycle[0], cycle[1], cycle[2]);
      return;
    }
    std::size_t top = 0, bottom = 0;
    for (std::size_t i = 1; i < k; ++i) {
      if (above(pt(cycle[i]), pt(cycle[top]))) top = i;
      if (above(pt(cycle[bottom]), pt(cycle[i]))) bottom = i;
    }
    // Left chain: counter-clockwise from top to bottom; right chain: from bottom back to top.
    // Merge both (each descends in sweep order) into u_1 (top) .. u_k (bottom).
    std::vector<std::size_t> order;
    std::vector<char> left;  // per entry of `order`
    order.reserve(k);
    left.reserve(k);
    std::size_t l = (top + 1) % k, r = (top + k - 1) % k;
    order.push_back(cycle[top]);
    left.push_back(1);
    while (l != bottom || r != bottom) {
      const bool take_left = r == bottom || (l != bottom && above(pt(cycle[l]), pt(cycle[r])));
      const std::size_t i = take_left ? l : r;
      MSUM_CHECK(above(pt(order.back()), pt(cycle[i])));  // monotone chains
      order.push_back(cycle[i]);
      left.push_back(take_left ? 1 : 0);
      if (take_left) {
        l = (l + 1) % k;
      } else {
        r = (r + k - 1) % k;
      }
    }
    order.push_back(cycle[bottom]);
    left.push_back(1);

    std::vector<std::size_t> stack = {0, 1};  // indices into `order`
    for (std::size_t j = 2; j + 1 < k; ++j) {
      if (left[j] != left[stack.back()]) {
        fan(order[j], stack, order);
        stack = {stack.back(), j};
      } else {
        std::size_t last = stack.back();
        stack.pop_back();
        while (!stack.empty() && cuts(order[j], order[last], order[stack.back()], left[j] != 0)) {
          if (left[j]) {
            emit(order[stack.back()], order[last], order[j]);
          } else {
            emit(order[j], order[last], order[stack.back()]);
          }
          last = stack.back();
          stack.pop_back();
        }
        stack.push_back(last);
        stack.push_back(j);
      }
    }
    fan(order[k - 1], stack, order);
  }

 private:
  const Point& pt(std::size_t v) const { return rings_.points[v]; }

  // The diagonal u - s, with p the stack top between them on one chain, lies inside the piece:
  // the turn at p is strictly convex.
  bool cuts(std::size_t u, std::size_t p, std::size_t s, bool left_chain) const {
    return left_chain ? orientation(pt(s), pt(p), pt(u)) == Sign::Positive
                      : orientation(pt(u), pt(p), pt(s)) == Sign::Positive;
  }

  // Triangles from apex u to every edge of the stack chain s_1 .. s_t (see the file comment for
  // a flat run).
  void fan(std::size_t u, const std::vector<std::size_t>& stack, const std::vector<std::size_t>& order) {
    const std::size_t t = stack.size();
    auto s = [&](std::size_t i) { return order[stack[i]]; };
    std::size_t run_begin = t, run_end = t;  // flat triangles (u, s_i, s_i+1) for run_begin <= i < run_end
    for (std::size_t i = 0; i + 1 < t; ++i) {
      if (orientation(pt(u), pt(s(i)), pt(s(i + 1))) != Sign::Zero) continue;
      if (run_begin == t) {
        run_begin = i;
      } else {
        MSUM_CHECK(run_end == i);  // one run: the chain is convex
      }
      run_end = i + 1;
    }
    if (run_begin == t) {
      for (std::size_t i = 0; i + 1 < t; ++i) emit(u, s(i), s(i + 1));
      return;
    }
    MSUM_CHECK(run_begin >= 1);  // s_1 is joined to u by an edge of the piece
    for (std::size_t i = 0; i + 2 <= run_begin; ++i) emit(u, s(i), s(i + 1));
    const std::size_t corner = s(run_begin - 1);
    for (std::size_t i = run_begin; i < run_end; ++i) emit(corner, s(i), s(i + 1));
    emit(corner, s(run_end), u);
    for (std::size_t i = run_end; i + 1 < t; ++i) emit(u, s(i), s(i + 1));
  }

  void emit(std::size_t a, std::size_t b, std::size_t c) {
    const Sign turn = orientation(pt(a), pt(b), pt(c));
    MSUM_CHECK(turn != Sign::Zero);
    if (turn == Sign::Positive) {
      out_.push_back({a, b, c});
    } else {
      out_.push_back({a, c, b});
    }
  }

  const RingVertices& rings_;
  std::vector<Triangle>& out_;
};

}  // namespace

std::optional<std::vector<Triangle>> monotone_triangulation(const RingVertices& rings) {
  std::optional<std::vector<VertexPair>> diagonals = monotone_diagonals(rings);
  if (!diagonals) return std::nullopt;
  std::vector<Triangle> triangles;
  triangles.reserve(rings.size());
  MonotonePiece piece(rings, triangles);
  for (const std::vector<std::size_t>& cycle : trace_pieces(rings, *diagonals)) piece.triangulate(cycle);
  return triangles;
}

}  // namespace msum::decompose_detail
