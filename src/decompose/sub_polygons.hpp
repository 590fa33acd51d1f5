// SPDX-License-Identifier: Apache-2.0
// The sub-polygons P(i, j) of a vertex ring that the triangulation programs of Section 3.1 share.
//
// The triangulations work on the sub-polygons of a vertex ring with positions 0..n-1: for positions
// i < j joined by a side (a ring edge or a diagonal of the table), P(i, j) is the polygon
// i, i+1, ..., j closed by the side (i, j); the whole ring is P(0, n-1). A triangulation of
// P(i, j) with j > i + 1 has exactly one triangle (i, k, j) on the side (i, j), and its apex k
// splits P(i, j) into P(i, k) and P(k, j). An apex is admissible when (i, k) and (k, j) are sides
// and the triangle turns strictly counter-clockwise (positive area: a vertex of exactly 180 degrees
// is never the middle corner of a triangle). Sides with both ends in P(i, j) do not interleave
// with (i, j), so they are sides of P(i, j) as well, and every P(i, j) has an admissible apex.
//
// Degrees: d_v = ring edges + diagonals at position v (2 + diagonals), as in graph_metrics.cpp.
// Inside P(i, j) let a and b be the degrees of i and j counting only edges of P(i, j) (the
// side (i, j) included; a ring edge P(i, i+1) has a = b = 1). Combining at apex k:
//   a(P(i, j)) = a(P(i, k)) + 1,  b(P(i, j)) = b(P(k, j)) + 1,  d_k = b(P(i, k)) + a(P(k, j)),
// and d_k is final: no edge outside P(i, j) reaches k. For a diagonal (i, j) the outside adds at
// least two edges at each end minus the shared side, so the final degree of i is >= a + 1.
// The end degrees of a sub-polygon are not final, which is why the paper's "global property
// updated in constant time" does not give an exact dynamic programme by itself: both exact
// programs (triangulations.cpp, triangulation_squares.cpp) carry the end degrees in their states.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

inline bool strictly_left(const Point& a, const Point& b, const Point& c) {
  return orientation(a, b, c) == Sign::Positive;
}

// Sides (ring edges and diagonals) of a ring and the sub-polygons they bound.
class SubPolygons {
 public:
  SubPolygons(const VertexRing& ring, const DiagonalTable& diagonals)
      : ring_(ring), diagonals_(diagonals), n_(ring.size()), partners_(n_), slot_(n_ * n_, kNoSlot) {
    MSUM_CHECK(n_ >= 3 && diagonals.size() == n_);
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::size_t j = i + 1; j < n_; ++j) {
        if (side(i, j)) partners_[i].push_back(static_cast<std::uint32_t>(j));
      }
    }
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::uint32_t j : partners_[i]) {
        if (j > i + 1) intervals_.push_back({static_cast<std::uint32_t>(i), j});
      }
    }
    std::stable_sort(intervals_.begin(), intervals_.end(),
                     [](const Interval& x, const Interval& y) { return x.j - x.i < y.j - y.i; });
    for (std::size_t s = 0; s < intervals_.size(); ++s) slot_[intervals_[s].i * n_ + intervals_[s].j] = s;
    MSUM_CHECK(!intervals_.empty() && intervals_.back().i == 0 && intervals_.back().j == n_ - 1);
  }

  struct Interval {
    std::uint32_t i, j;
  };

  std::size_t size() const { return n_; }
  const VertexRing& ring() const { return ring_; }
  const DiagonalTable& diagonals() const { return diagonals_; }
  /// A ring edge or a diagonal, i < j.
  bool side(std::size_t i, std::size_t j) const { return j == i + 1 || (i == 0 && j == n_ - 1) || diagonals_(i, j); }
  /// Sub-polygons P(i, j) with j > i + 1, by increasing j - i; the whole ring comes last.
  const std::vector<Interval>& intervals() const { return intervals_; }
  /// Index of P(i, j) in intervals() (j > i + 1, side(i, j)).
  std::size_t slot(std::size_t i, std::size_t j) const { return slot_[i * n_ + j]; }

  /// Calls f(k) for every admissible apex of P(i, j), by increasing k.
  template <class F>
  void for_each_apex(std::size_t i, std::size_t j, F&& f) const {
    const std::vector<std::uint32_t>& from_i = partners_[i];
    for (auto it = from_i.begin(); it != from_i.end() && *it < j; ++it) {
      const std::size_t k = *it;
      if (side(k, j) && strictly_left(ring_.points[i], ring_.points[k], ring_.points[j])) f(k);
    }
  }

  /// Lower bound on the degree of each position: 2, or 3 when its corner is not a strict left
  /// turn (a reflex or straight corner is never a triangle's corner, so it needs a diagonal).
  std::uint32_t least_degree(std::size_t v) const {
    return strictly_left(ring_.points[ring_.prev(v)], ring_.points[v], ring_.points[ring_.next(v)]) ? 2 : 3;
  }

 private:
  static constexpr std::size_t kNoSlot = std::numeric_limits<std::size_t>::max();
  const VertexRing& ring_;
  const DiagonalTable& diagonals_;
  std::size_t n_;
  std::vector<std::vector<std::uint32_t>> partners_;  // partners_[i]: j > i with side(i, j), sorted
  std::vector<Interval> intervals_;
  std::vector<std::size_t> slot_;
};

inline void add_if_diagonal(std::vector<Diagonal>& out, std::size_t i, std::size_t j, std::size_t n) {
  if (j > i + 1 && !(i == 0 && j == n - 1)) out.emplace_back(i, j);
}

// Splits each sub-polygon at the admissible apex nearest the middle of its positions.
inline std::vector<Diagonal> naive_triangulation_of(const SubPolygons& sub) {
  const std::size_t n = sub.size();
  std::vector<Diagonal> out;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j == i + 1) continue;
    std::size_t apex = n;
    // i and j by init-capture: clang 14 cannot capture structured bindings (P1091, clang 16).
    sub.for_each_apex(i, j, [&, i = i, j = j](std::size_t k) {
      const auto off_middle = [&](std::size_t x) { return 2 * x > i + j ? 2 * x - (i + j) : (i + j) - 2 * x; };
      if (apex == n || off_middle(k) < off_middle(apex)) apex = k;
    });
    MSUM_CHECK(apex != n);  // every sub-polygon has a triangle on its closing side
    add_if_diagonal(out, i, apex, n);
    add_if_diagonal(out, apex, j, n);
    stack.emplace_back(i, apex);
    stack.emplace_back(apex, j);
  }
  return out;
}

}  // namespace msum::decompose_detail
