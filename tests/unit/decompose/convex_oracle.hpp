// SPDX-License-Identifier: Apache-2.0
// Test oracle: every convex decomposition without Steiner points of a small simple polygon.
//
// Depth-first search over the ring's diagonals (all of them, not only those with a reflex end)
// in order of their first end: a diagonal is taken only if its ends do not interleave with a
// diagonal already taken. Once every diagonal with first end v is decided, v's diagonals are
// final and v is checked: around v, in the order next position, diagonal ends by increasing
// offset, previous position, every angle between consecutive ones must be at most 180 degrees
// (own cross/dot products). Pieces of a simple polygon cut by non-crossing diagonals are simple,
// so they are then convex. Exponential; for rings of about a dozen vertices.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "decompose/decompose_internal.hpp"
#include "msum/kernel_metrics.hpp"

namespace msum::test_oracle {

using decompose_detail::Diagonal;
using msum::RootSum;
using decompose_detail::VertexRing;

__extension__ typedef __int128 I128;

// Left turn or straight on at b when walking a -> b -> c.
inline bool at_most_180(const Point& a, const Point& b, const Point& c) {
  const I128 cross = I128(b.x - a.x) * (c.y - b.y) - I128(b.y - a.y) * (c.x - b.x);
  if (cross != 0) return cross > 0;
  const I128 dot = I128(a.x - b.x) * (c.x - b.x) + I128(a.y - b.y) * (c.y - b.y);
  return dot < 0;
}

class ConvexDecompositions {
 public:
  ConvexDecompositions(const VertexRing& ring, const decompose_detail::DiagonalTable& all_diagonals)
      : ring_(ring), n_(ring.size()), incident_(n_) {
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::size_t j = i + 1; j < n_; ++j) {
        if (all_diagonals(i, j)) diagonals_.emplace_back(i, j);
      }
    }
  }

  /// Calls visit(diagonals) for each convex decomposition.
  void for_each(const std::function<void(const std::vector<Diagonal>&)>& visit) {
    visit_ = &visit;
    chosen_.clear();
    search(0, 0);
  }

 private:
  bool crosses(const Diagonal& d) const {
    for (const Diagonal& c : chosen_) {
      const bool inside_first = d.first > c.first && d.first < c.second;
      const bool inside_second = d.second > c.first && d.second < c.second;
      const bool shares = d.first == c.first || d.first == c.second || d.second == c.first || d.second == c.second;
      if (!shares && inside_first != inside_second) return true;
    }
    return false;
  }

  bool vertex_convex(std::size_t v) const {
    std::vector<std::size_t> around{(v + 1) % n_};
    std::vector<std::size_t> ends = incident_[v];
    auto offset = [&](std::size_t w) { return (w + n_ - v) % n_; };
    std::sort(ends.begin(), ends.end(), [&](std::size_t a, std::size_t b) { return offset(a) < offset(b); });
    around.insert(around.end(), ends.begin(), ends.end());
    around.push_back((v + n_ - 1) % n_);
    for (std::size_t k = 0; k + 1 < around.size(); ++k) {
      if (!at_most_180(ring_.points[around[k + 1]], ring_.points[v], ring_.points[around[k]])) return false;
    }
    return true;
  }

  // Decides diagonals from index `at` on; vertices below `checked` are final and convex.
  void search(std::size_t at, std::size_t checked) {
    const std::size_t first = at < diagonals_.size() ? diagonals_[at].first : n_;
    for (std::size_t v = checked; v < first; ++v) {
      if (!vertex_convex(v)) return;
    }
    checked = std::max(checked, first);
    if (at == diagonals_.size()) {
      (*visit_)(chosen_);
      return;
    }
    const Diagonal d = diagonals_[at];
    search(at + 1, checked);  // without d
    if (!crosses(d)) {
      chosen_.push_back(d);
      incident_[d.first].push_back(d.second);
      incident_[d.second].push_back(d.first);
      search(at + 1, checked);
      incident_[d.first].pop_back();
      incident_[d.second].pop_back();
      chosen_.pop_back();
    }
  }

  const VertexRing& ring_;
  std::size_t n_;
  std::vector<Diagonal> diagonals_;
  std::vector<Diagonal> chosen_;
  std::vector<std::vector<std::size_t>> incident_;
  const std::function<void(const std::vector<Diagonal>&)>* visit_ = nullptr;
};

inline RootSum total_length(const VertexRing& ring, const std::vector<Diagonal>& diagonals) {
  RootSum sum;
  for (const Diagonal& d : diagonals) sum += RootSum::length(ring.points[d.first], ring.points[d.second]);
  return sum;
}

inline RootSum ring_perimeter(const VertexRing& ring) {
  RootSum sum;
  for (std::size_t k = 0; k < ring.size(); ++k) sum += RootSum::length(ring.points[k], ring.points[ring.next(k)]);
  return sum;
}

/// For each piece count k (index k), the minimum total diagonal length over decompositions into
/// exactly k pieces (empty RootSum and absent flag when there is none), by the search above.
struct ExactCurve {
  std::vector<bool> present;
  std::vector<RootSum> length;
  std::size_t decompositions = 0;
};

inline ExactCurve exact_curve(const VertexRing& ring) {
  const decompose_detail::DiagonalTable all(ring, false);
  ConvexDecompositions search(ring, all);
  ExactCurve curve;
  curve.present.assign(ring.size() + 1, false);
  curve.length.assign(ring.size() + 1, RootSum());
  search.for_each([&](const std::vector<Diagonal>& diagonals) {
    ++curve.decompositions;
    const std::size_t k = diagonals.size() + 1;
    const RootSum l = total_length(ring, diagonals);
    if (!curve.present[k] || compare(l, curve.length[k]) == Sign::Negative) {
      curve.present[k] = true;
      curve.length[k] = l;
    }
  });
  return curve;
}

}  // namespace msum::test_oracle
