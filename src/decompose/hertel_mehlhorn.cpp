// SPDX-License-Identifier: Apache-2.0
// Hertel-Mehlhorn: triangulate, then remove every diagonal not essential at either end.
//
// Not one of the paper's methods: Hertel and Mehlhorn's 4-approximation of the minimum convex
// decomposition, beside the paper's Section 3.2 (convex decompositions without Steiner points).
// Steps: (1) a triangulation (ear_triangulation.cpp; naive_triangulation with the diagonal
// table if ear clipping finds no ear); (2) around every position, its neighbours (next
// position, diagonal ends, previous position) in increasing ring offset, which is their angular
// order inside the corner (ring_pieces.cpp); (3) one pass over the diagonals:
// a diagonal (u, w) is inessential when removing it leaves the merged piece convex at both ends,
// i.e. at u, with p and q its neighbours just before and after w, the turn q -> u -> p is convex
// (convex_turn: left or straight, not turning back), and likewise at w; an inessential diagonal
// is removed at once. Removing a diagonal only widens the angles at the ends of the others, so
// a diagonal found essential stays essential and one pass leaves only essential diagonals.
// Every piece stays convex: merging changes angles only at the removed diagonal's ends.
// Bound: each remaining diagonal is essential at a reflex end and a reflex corner has at most
// two essential diagonals, so at most 2r diagonals and 2r + 1 pieces, within 4 times the optimum
// (at least ceil(r / 2) + 1 pieces). Complexity O(n^2) for the triangulation,
// O(sum of squared degrees) <= O(n^2) for the pass (each test finds w among the neighbours of
// u). Predicates: convex_turn on grid points (exact).
// Holes: the ring is bridged (footnote 4); the bridges stay, so the bound on pieces counts the
// corners at bridge ends as they appear in the ring and is not the bound for the holed polygon.
#include <algorithm>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

namespace {

class DiagonalRemover {
 public:
  DiagonalRemover(const VertexRing& ring, const std::vector<Diagonal>& diagonals) : ring_(ring), around_(ring.size()) {
    const std::size_t n = ring.size();
    for (std::size_t v = 0; v < n; ++v) {
      around_[v].push_back(ring.next(v));
      around_[v].push_back(ring.prev(v));
    }
    for (const Diagonal& d : diagonals) {
      around_[d.first].push_back(d.second);
      around_[d.second].push_back(d.first);
    }
    for (std::size_t v = 0; v < n; ++v) {
      std::sort(around_[v].begin(), around_[v].end(),
                [&](std::size_t a, std::size_t b) { return offset(v, a) < offset(v, b); });
    }
  }

  /// Removing (u, w) keeps the merged piece convex at u and at w.
  bool inessential(const Diagonal& d) const { return convex_without(d.first, d.second) && convex_without(d.second, d.first); }

  void remove(const Diagonal& d) {
    erase(d.first, d.second);
    erase(d.second, d.first);
  }

 private:
  std::size_t offset(std::size_t from, std::size_t to) const { return (to + ring_.size() - from) % ring_.size(); }

  std::size_t index_of(std::size_t u, std::size_t w) const {
    const std::vector<std::size_t>& nb = around_[u];
    const auto it = std::find(nb.begin(), nb.end(), w);
    MSUM_CHECK(it != nb.end() && it != nb.begin() && it + 1 != nb.end());  // a diagonal, not a ring edge
    return static_cast<std::size_t>(it - nb.begin());
  }

  // At u, the pieces on both sides of (u, w) merged: from q (after w) to p (before w).
  bool convex_without(std::size_t u, std::size_t w) const {
    const std::size_t k = index_of(u, w);
    const std::size_t p = around_[u][k - 1], q = around_[u][k + 1];
    return convex_turn(ring_.points[q], ring_.points[u], ring_.points[p]);
  }

  void erase(std::size_t u, std::size_t w) {
    std::vector<std::size_t>& nb = around_[u];
    nb.erase(nb.begin() + static_cast<std::ptrdiff_t>(index_of(u, w)));
  }

  const VertexRing& ring_;
  std::vector<std::vector<std::size_t>> around_;
};

}  // namespace

std::vector<Diagonal> hertel_mehlhorn(const VertexRing& ring, const DiagonalTable& diagonals) {
  return hertel_mehlhorn_of(ring, naive_triangulation(ring, diagonals));
}

std::vector<Diagonal> hertel_mehlhorn_of(const VertexRing& ring, const std::vector<Diagonal>& triangulation) {
  DiagonalRemover remover(ring, triangulation);
  std::vector<Diagonal> kept;
  for (const Diagonal& d : triangulation) {
    if (remover.inessential(d)) {
      remover.remove(d);
    } else {
      kept.push_back(d);
    }
  }
  return kept;
}

}  // namespace msum::decompose_detail
