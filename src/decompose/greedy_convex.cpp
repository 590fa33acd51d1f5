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
// (4) take the first candidate whose open diagonal meets no edge of the sub-polygon (edges at v
//     or w are covered by the cone tests of step 2); split along it and push both halves.
// Every reflex vertex of a simple polygon sees some vertex through a diagonal, so step (4) always
// succeeds (checked). Each split makes both halves smaller, so the loop ends after at most n - 3
// diagonals. Collinear vertices are legal: an angle of exactly 180 degrees is not reflex.
// Complexity: O(n log n) per diagonal for the ranking plus O(n) per visibility test, O(r n log n)
// in typical inputs and O(r n^2) in the worst case. Predicates: grid orientations (degree 2,
// exact in __int128) and squared distances (degree 2, < 2^65, exact in __int128).
#include <algorithm>
#include <cstdint>
#include <numeric>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

namespace {

__extension__ typedef __int128 i128;

using Indices = std::vector<std::uint32_t>;

// Closed grid segments [a, b] and [c, d] share a point.
bool grid_segments_meet(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Sign o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  if (o1 != Sign::Zero && o1 == o2) return false;
  const Sign o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o3 != Sign::Zero && o3 == o4) return false;
  if (o1 == Sign::Zero && o2 == Sign::Zero) {
    // Collinear: the lexicographic extents must overlap.
    const Point lo1 = std::min(a, b), hi1 = std::max(a, b);
    const Point lo2 = std::min(c, d), hi2 = std::max(c, d);
    return !(hi1 < lo2) && !(hi2 < lo1);
  }
  return true;
}

// |p - q|^2: differences < 2^32, so the sum of squares < 2^65.
i128 squared_distance(const Point& p, const Point& q) {
  const i128 dx = p.x - q.x, dy = p.y - q.y;
  return dx * dx + dy * dy;
}

class GreedySplitter {
 public:
  explicit GreedySplitter(const Ring& ring) : p_(ring) {}

  MethodOutput run() {
    MethodOutput out;
    std::vector<Indices> work(1);
    work[0].resize(p_.size());
    std::iota(work[0].begin(), work[0].end(), std::uint32_t{0});
    while (!work.empty()) {
      Indices poly = std::move(work.back());
      work.pop_back();
      const std::size_t m = poly.size();
      std::size_t k = 0;
      while (k < m && !is_reflex(corner(poly, k))) ++k;
      if (k == m) {
        RatRing piece;
        piece.reserve(m);
        for (std::uint32_t i : poly) piece.emplace_back(p_[i]);
        out.pieces.push_back(without_straight_vertices(piece));
        continue;
      }
      const std::size_t j = choose_diagonal(poly, k);
      ++out.chords;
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

  struct Candidate {
    std::size_t index;
    int rank;  // 2: eliminates both ends, 1: eliminates the reflex start, 0: neither
    i128 distance;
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
        if (is_reflex(at_w) && splits_convex(at_w, at_v.apex)) rank = 2;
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

  // The open segment between vertices k and j meets no edge that avoids both of them.
  bool is_diagonal(const Indices& poly, std::size_t k, std::size_t j) const {
    const std::size_t m = poly.size();
    const Point& a = p_[poly[k]];
    const Point& b = p_[poly[j]];
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t i2 = (i + 1) % m;
      if (i == k || i == j || i2 == k || i2 == j) continue;
      if (grid_segments_meet(a, b, p_[poly[i]], p_[poly[i2]])) return false;
    }
    return true;
  }

  const Ring& p_;
};

}  // namespace

MethodOutput greedy_convex(const Ring& outer) { return GreedySplitter(outer).run(); }

}  // namespace msum::decompose_detail
