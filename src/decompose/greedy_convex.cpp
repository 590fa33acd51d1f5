// SPDX-License-Identifier: Apache-2.0
// Greedy convex decomposition without Steiner points (paper Section 3.2).
//
// Like naive triangulation, but a sub-polygon without a reflex vertex is kept as a piece.
// Steps, on a work list of sub-polygons (vertex index lists of the input ring, counter-clockwise):
// (1) find a reflex vertex v of the sub-polygon; if there is none, emit it as a convex piece;
// (2) gather the candidate endpoints w: not v or its neighbours, with the direction v->w strictly
//     inside the interior angle at v and the direction w->v strictly inside the angle at w;
// (3) rank them: first those whose diagonal also splits the reflex w into angles <= 180 degrees
//     and splits v so (two reflex vertices eliminated), then those that split v so, then the rest;
//     nearer first within a rank (exact squared distance);
// (4) take the first candidate that is a diagonal (DiagonalTable); split along it and push both
//     halves. Holes are bridged first (vertex_ring.cpp), so the ring may be weakly simple.
// Every reflex vertex of a (weakly) simple polygon sees some vertex through a diagonal, so step (4) always
// succeeds (checked). Each split makes both halves smaller, so the loop ends after at most n - 3
// diagonals. Collinear vertices are legal: an angle of exactly 180 degrees is not reflex.
// Complexity: O(n log n) per diagonal for the ranking, O(1) per visibility lookup, after the
// O(n^3) worst-case table. Predicates: grid orientations (degree 2,
// exact in __int128) and the kernel's squared_distance (degree 2, < 2^65, exact in __int128).
#include <algorithm>
#include <cstdint>
#include <numeric>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

namespace {


using Indices = std::vector<std::uint32_t>;

class GreedySplitter {
 public:
  GreedySplitter(const VertexRing& ring, const DiagonalTable& diagonals)
      : p_(ring.points), diagonals_(diagonals) {}

  std::vector<Diagonal> run() {
    std::vector<Diagonal> out;
    std::vector<Indices> work(1);
    work[0].resize(p_.size());
    std::iota(work[0].begin(), work[0].end(), std::uint32_t{0});
    while (!work.empty()) {
      Indices poly = std::move(work.back());
      work.pop_back();
      const std::size_t m = poly.size();
      std::size_t k = 0;
      while (k < m && !reflex_in(poly, k)) ++k;
      if (k == m) continue;  // convex: a piece
      const std::size_t j = choose_diagonal(poly, k);
      out.emplace_back(std::min(poly[k], poly[j]), std::max(poly[k], poly[j]));
      // Both halves keep the counter-clockwise order: k..j and j..k, cyclically.
      Indices first, second;
      for (std::size_t i = k;; i = (i + 1) % m) {
        first.push_back(poly[i]);
        if (i == j) break;
      }
      for (std::size_t i = j;; i = (i + 1) % m) {
        second.push_back(poly[i]);
        if (i == k) break;
      }
      work.push_back(std::move(first));
      work.push_back(std::move(second));
    }
    return out;
  }

 private:
  Corner corner(const Indices& poly, std::size_t k) const {
    const std::size_t m = poly.size();
    return Corner{p_[poly[k]], p_[poly[(k + 1) % m]], p_[poly[(k + m - 1) % m]]};
  }

  // Reflex in the sub-polygon; turning back (at a bridge end) counts as reflex too.
  bool reflex_in(const Indices& poly, std::size_t k) const {
    const Corner c = corner(poly, k);
    return !convex_turn(c.in, c.apex, c.out);
  }

  struct Candidate {
    std::size_t index;
    int rank;  // 2: eliminates both ends, 1: eliminates the reflex start, 0: neither
    detail::UInt128 distance;
  };

  std::size_t choose_diagonal(const Indices& poly, std::size_t k) const {
    const std::size_t m = poly.size();
    const Corner at_v = corner(poly, k);
    std::vector<Candidate> candidates;
    for (std::size_t j = 0; j < m; ++j) {
      if (j == k || j == (k + 1) % m || j == (k + m - 1) % m) continue;
      const Point& w = p_[poly[j]];
      if (!points_into(at_v, w)) continue;
      const Corner at_w = corner(poly, j);
      if (!points_into(at_w, at_v.apex)) continue;
      int rank = 0;
      if (splits_convex(at_v, w)) {
        rank = 1;
        if (reflex_in(poly, j) && splits_convex(at_w, at_v.apex)) rank = 2;
      }
      candidates.push_back({j, rank, squared_distance(at_v.apex, w)});
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
      if (a.rank != b.rank) return a.rank > b.rank;
      if (a.distance != b.distance) return a.distance < b.distance;
      return a.index < b.index;
    });
    for (const Candidate& c : candidates) {
      if (is_diagonal(poly, k, c.index)) return c.index;
    }
    throw InternalError("greedy-convex: a reflex vertex without a diagonal");
  }

  // A diagonal of the whole ring with both ends in a face of the current subdivision is a
  // diagonal of that face: its ends do not interleave with any diagonal bounding the face.
  bool is_diagonal(const Indices& poly, std::size_t k, std::size_t j) const { return diagonals_(poly[k], poly[j]); }

  const std::vector<Point>& p_;
  const DiagonalTable& diagonals_;
};

}  // namespace

std::vector<Diagonal> greedy_convex(const VertexRing& ring, const DiagonalTable& diagonals) {
  return GreedySplitter(ring, diagonals).run();
}

}  // namespace msum::decompose_detail
