// SPDX-License-Identifier: Apache-2.0
// A triangulation without the diagonal table: ear clipping on the (bridged) vertex ring, O(n^2).
//
// The paper's naive triangulation (Section 3.1) takes any diagonal; which one does not matter. The
// table of all diagonals costs O(n^2) pairs times O(n) each (seconds at a few thousand vertices),
// so `naive-triangulation` and Hertel-Mehlhorn clip ears instead. An ear is a position v whose
// neighbours u, w in the remaining ring make a strict left turn u -> v -> w with no remaining
// position in the closed triangle u, v, w other than u, v, w themselves and positions at the same
// point as u, v or w (the other copy of a bridge end: its corner is disjoint from the triangle's,
// so its edges cannot enter it; one whose edge joins u's point to w's blocks). Then u-w is a diagonal of the remaining ring (no edge reaches the
// triangle without an end in it), hence of the original one. Candidates are tested by a box
// filter over the remaining positions; after a clip only u and w change. O(n) per test, O(n)
// tests per clip in the worst case but about three in practice. Returns nothing when no ear is
// left before three positions remain (not expected for a weakly simple ring; the caller then
// falls back to the table).
#include <algorithm>
#include <optional>

#include "decompose/decompose_internal.hpp"
#include "kernel/budget_tick.hpp"

namespace msum::decompose_detail {

namespace {

class EarClipper {
 public:
  explicit EarClipper(const VertexRing& ring) : ring_(ring), n_(ring.size()), prev_(n_), next_(n_), alive_(n_, 1) {
    for (std::size_t i = 0; i < n_; ++i) {
      prev_[i] = ring.prev(i);
      next_[i] = ring.next(i);
    }
  }

  std::optional<std::vector<Diagonal>> run() {
    std::vector<Diagonal> out;
    std::size_t remaining = n_, v = 0, failures = 0;
    while (remaining > 3) {
      if (is_ear(v)) {
        const std::size_t u = prev_[v], w = next_[v];
        out.emplace_back(std::min(u, w), std::max(u, w));
        next_[u] = w;
        prev_[w] = u;
        alive_[v] = 0;
        --remaining;
        failures = 0;
        v = u;  // u's corner changed: try it first
      } else {
        if (++failures > remaining) return std::nullopt;  // a full turn without an ear
        v = next_[v];
      }
    }
    return out;
  }

 private:
  bool is_ear(std::size_t v) const {
    const std::size_t u = prev_[v], w = next_[v];
    const Point &a = ring_.points[u], &b = ring_.points[v], &c = ring_.points[w];
    if (orientation(a, b, c) != Sign::Positive) return false;
    const Coord x0 = std::min({a.x, b.x, c.x}), x1 = std::max({a.x, b.x, c.x});
    const Coord y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
    for (std::size_t p = next_[w]; p != u; p = next_[p]) {
      detail::budget_tick();
      const Point& z = ring_.points[p];
      if (z.x < x0 || z.x > x1 || z.y < y0 || z.y > y1) continue;
      // The other copy of a bridge end: its corner is disjoint from the triangle's, unless its
      // edge runs from one end of the diagonal to the other (the diagonal would be that edge).
      if (z == b) continue;
      if (z == a || z == c) {
        const Point& other = z == a ? c : a;
        if (ring_.points[next_[p]] == other || ring_.points[prev_[p]] == other) return false;
        continue;
      }
      if (orientation(a, b, z) != Sign::Negative && orientation(b, c, z) != Sign::Negative &&
          orientation(c, a, z) != Sign::Negative) {
        return false;  // in the closed triangle: it would touch or cross the diagonal
      }
    }
    return true;
  }

  const VertexRing& ring_;
  std::size_t n_;
  std::vector<std::size_t> prev_, next_;
  std::vector<char> alive_;
};

}  // namespace

std::optional<std::vector<Diagonal>> ear_triangulation(const VertexRing& ring) {
  if (ring.size() < 3) return std::vector<Diagonal>{};
  return EarClipper(ring).run();
}

}  // namespace msum::decompose_detail
